#pragma once
// The one dispatch helper of icetank, and the only way into parallelism (docs/architecture.md,
// "Parallelism"): parallel loops, ordered reductions, the exclusive scan of count -> scan -> fill, the
// deterministic sort, and the kernel annotation. No other file includes a TBB algorithm header.
//
// Every kernel is a plain functor over an index range. When Kokkos' default execution space is parallel
// (a Kokkos built with OpenMP, Threads or CUDA) the range runs there; with Debian's Serial-only Kokkos it runs
// on TBB's thread pool, whose size the Runtime sets from the scenario or the command line.
//
// Determinism: parallelFor bodies write only to their own index, so the result never depends on the
// schedule. Reductions go through parallelReduceOrdered, which cuts the range into blocks whose size does not
// depend on the thread count and combines the block results serially, in index order. Sorts go through
// parallelSort, whose comparator must be a strict total order (checked in validation builds).
#include "kernels/assert.hpp"
#include "kernels/kernel.hpp"   // ICETANK_KERNEL

#include <Kokkos_Core.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <cstddef>
#include <cstdint>
#include <vector>


namespace icetank {

using Index = std::int64_t;

namespace detail {
// True when Kokkos itself can run threads; then we hand kernels to Kokkos, else to TBB.
#if defined(KOKKOS_ENABLE_OPENMP) || defined(KOKKOS_ENABLE_THREADS) || defined(KOKKOS_ENABLE_CUDA) || \
    defined(KOKKOS_ENABLE_HIP) || defined(KOKKOS_ENABLE_SYCL)
inline constexpr bool kKokkosIsParallel = true;
#else
inline constexpr bool kKokkosIsParallel = false;
#endif
// Below this many items a kernel runs inline: task spawn costs more than the work.
inline constexpr Index kSerialCutoff = 256;

// Inside a TBB task, View copies must not touch the allocation reference counts: Kokkos does the same in
// its own parallel regions (tracking is thread-local), and counts updated from several threads at once
// are what would otherwise free a buffer that is still in use. Restores the previous state on exit.
class ViewTrackingOff {
 public:
  ViewTrackingOff() : was_on_(Kokkos::Impl::SharedAllocationRecord<void, void>::tracking_enabled() != 0) {
    if (was_on_) Kokkos::Impl::SharedAllocationRecord<void, void>::tracking_disable();
  }
  ~ViewTrackingOff() {
    if (was_on_) Kokkos::Impl::SharedAllocationRecord<void, void>::tracking_enable();
  }
  ViewTrackingOff(const ViewTrackingOff&) = delete;
  ViewTrackingOff& operator=(const ViewTrackingOff&) = delete;

 private:
  bool was_on_;
};
}  // namespace detail

// Runs body(i) for i in [0, n). `label` names the kernel in profiles ("icetank::fluid::buoyancy").
template <class Body>
void parallelFor(const char* label, Index n, const Body& body) {
  if (n <= 0) return;
  if constexpr (detail::kKokkosIsParallel) {
    Kokkos::parallel_for(label, Kokkos::RangePolicy<Kokkos::DefaultExecutionSpace>(0, n),
                         KOKKOS_LAMBDA(const Index i) { body(i); });
  } else {
    (void)label;
    if (n <= detail::kSerialCutoff) {
      for (Index i = 0; i < n; ++i) body(i);
      return;
    }
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, 64), [&](const tbb::blocked_range<Index>& r) {
      detail::ViewTrackingOff no_tracking;
      for (Index i = r.begin(); i != r.end(); ++i) body(i);
    });
  }
}

// Runs body(i) for i in [0, n) on the host when every item is heavy (tens of microseconds or more, e.g. one
// fracture candidate with exact CGAL Booleans): no inline cutoff and grain 1, so even a few items spread over
// the threads. Bodies may allocate and use host libraries; they still write only to their own index.
template <class Body>
void parallelForCoarse(const char* label, Index n, const Body& body) {
  if (n <= 0) return;
  if constexpr (detail::kKokkosIsParallel) {
    Kokkos::parallel_for(label, Kokkos::RangePolicy<Kokkos::DefaultHostExecutionSpace>(0, n),
                         [&](const Index i) { body(i); });
  } else {
    (void)label;
    if (n == 1) {
      body(0);
      return;
    }
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, 1), [&](const tbb::blocked_range<Index>& r) {
      detail::ViewTrackingOff no_tracking;
      for (Index i = r.begin(); i != r.end(); ++i) body(i);
    });
  }
}

namespace detail {
// Runs body(b) for every block b in [0, n_blocks). A block is already a batch of items, so unlike
// parallelFor there is no inline cut-off on the block count and the grain is one block: a 50 000-floe
// kernel in 4096-item blocks is 13 blocks, which parallelFor would have run inline on one thread.
template <class Body>
void forEachBlock(const char* label, Index n_blocks, const Body& body) {
  if constexpr (kKokkosIsParallel) {
    parallelFor(label, n_blocks, body);
  } else {
    (void)label;
    if (n_blocks == 1) {
      body(0);
      return;
    }
    tbb::parallel_for(tbb::blocked_range<Index>(0, n_blocks, 1), [&](const tbb::blocked_range<Index>& r) {
      ViewTrackingOff no_tracking;
      for (Index b = r.begin(); b != r.end(); ++b) body(b);
    });
  }
}
}  // namespace detail

// Runs body(begin, end) over fixed blocks of `block` items; block boundaries never depend on threads.
template <class Body>
void parallelForBlocks(const char* label, Index n, Index block, const Body& body) {
  if (n <= 0) return;
  const Index n_blocks = (n + block - 1) / block;
  if constexpr (detail::kKokkosIsParallel) {
    // By value: Kokkos copies the block functor to where it runs (a device), so it must hold the body, not a
    // reference to it.
    parallelFor(label, n_blocks, [=](Index b) {
      const Index begin = b * block;
      const Index end = begin + block < n ? begin + block : n;
      body(begin, end);
    });
  } else {
    detail::forEachBlock(label, n_blocks, [&](Index b) {
      const Index begin = b * block;
      const Index end = begin + block < n ? begin + block : n;
      body(begin, end);
    });
  }
}

// Deterministic reduction: map(begin, end) -> T per fixed block, then combine(acc, part) serially in order.
// By value: the block body holds copies of `map`, of the bounds and of the slot View (as a device kernel
// would), writes its result to its own slot, and the reduction returns T; nothing is shared but the slots.
// T must be trivially copyable (the slots are not initialized: every block writes its own).
template <class T, class Map, class Combine>
T parallelReduceOrdered(const char* label, Index n, T init, const Map& map, const Combine& combine,
                        Index block = 4096) {
  if (n <= 0) return init;
  const Index n_blocks = (n + block - 1) / block;
  if constexpr (!detail::kKokkosIsParallel) {
    // One block runs inline on TBB's side (forEachBlock would too): no slots to allocate, the same bits.
    if (n_blocks == 1) return combine(init, map(Index{0}, n));
  }
  const Kokkos::View<T*> slots(Kokkos::view_alloc("icetank::reduce_slots", Kokkos::WithoutInitializing),
                               static_cast<std::size_t>(n_blocks));
  detail::forEachBlock(label, n_blocks, [=](Index b) {
    const Index begin = b * block;
    const Index end = begin + block < n ? begin + block : n;
    slots(b) = map(begin, end);
  });
  T acc = init;
  for (Index b = 0; b < n_blocks; ++b) acc = combine(acc, slots(b));
  return acc;
}

// Exclusive prefix sum of counts[0..n) into offsets[0..n], offsets[n] = total. Serial: it is memory-bound
// and runs once per stage; the count/scan/fill idiom of variable-length outputs uses it.
template <class CountT, class OffsetT>
OffsetT exclusiveScan(const CountT* counts, Index n, OffsetT* offsets) {
  OffsetT sum = 0;
  for (Index i = 0; i < n; ++i) {
    offsets[i] = sum;
    sum += static_cast<OffsetT>(counts[i]);
  }
  offsets[n] = sum;
  return sum;
}

// The same in place: v[0..n) holds counts on entry and their offsets on return, v[n] the total (v has n + 1
// entries). The count pass writes v[i], this turns it into the fill pass's start indices.
template <class OffsetT>
OffsetT exclusiveScanInPlace(OffsetT* v, Index n) {
  OffsetT sum = 0;
  for (Index i = 0; i < n; ++i) {
    const OffsetT c = v[i];
    v[i] = sum;
    sum += c;
  }
  v[n] = sum;
  return sum;
}

// Sorts [first, last) by `less` in parallel (tbb::parallel_sort on the host, which is not stable).
// Deterministic because `less` must be a strict total order on the elements present: no two of them
// equivalent (a key with a unique field, e.g. an index, as the last tie-breaker), so the sorted sequence is
// unique whatever the schedule. Validation builds check that the result is strictly increasing.
template <class RandomIt, class Less>
void parallelSort(const char* label, RandomIt first, RandomIt last, const Less& less) {
  (void)label;
  tbb::parallel_sort(first, last, less);
  if constexpr (kValidationBuild) {
    for (RandomIt it = first; it != last && it + 1 != last; ++it)
      ICETANK_ASSERT(less(*it, *(it + 1)), "parallelSort needs a total order: two elements compare equivalent");
  }
}

}  // namespace icetank
