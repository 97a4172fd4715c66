#pragma once
// atomicStoreRelaxed: the store of a kernel body in which several items may write the same value to one place
// (e.g. marking the bodies of the contacts). Relaxed: nothing else is ordered by it; the launch's end is.
//
// When Kokkos runs the bodies (a parallel Kokkos, e.g. a device) it is Kokkos' atomic. Kokkos 3.4 offers
// atomic_store only as Kokkos::Impl::atomic_store; its public store is atomic_assign. On TBB with Debian's
// Serial-only Kokkos, Kokkos' atomics are plain stores (KOKKOS_INTERNAL_NOT_PARALLEL selects
// KOKKOS_ENABLE_SERIAL_ATOMICS), which would race between TBB's threads, so the host path is the compiler's
// relaxed atomic store (a plain mov on x86-64).
#include "kernels/kernel.hpp"   // ICETANK_KERNEL

#include <Kokkos_Atomic.hpp>

namespace icetank {

template <class T>
ICETANK_KERNEL inline void atomicStoreRelaxed(T* dst, T value) {
#if defined(KOKKOS_ENABLE_OPENMP) || defined(KOKKOS_ENABLE_THREADS) || defined(KOKKOS_ENABLE_CUDA) || \
    defined(KOKKOS_ENABLE_HIP) || defined(KOKKOS_ENABLE_SYCL)
  Kokkos::atomic_assign(dst, value);
#else
  __atomic_store_n(dst, value, __ATOMIC_RELAXED);
#endif
}

}  // namespace icetank
