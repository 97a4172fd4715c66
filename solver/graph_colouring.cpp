#include "solver/graph_colouring.hpp"

#include "kernels/parallel.hpp"

#include <algorithm>
#include <cassert>

namespace icetank {

namespace {

// Lowest clear bit of `used` below kMaxColours, or -1.
int lowestFreeColour(std::uint32_t used) {
  const std::uint32_t free_bits = ~used;
  if (free_bits == 0) return -1;
  const int c = __builtin_ctz(free_bits);
  return c < kMaxColours ? c : -1;
}

}  // namespace

void GraphColouring::colour(const ColouringInput& in, bool persistent, Colouring& out) {
  const std::int64_t n = in.manifolds();
  const std::int64_t n_bodies = static_cast<std::int64_t>(in.body_counts.size());
  bits_.assign(static_cast<std::size_t>(n_bodies), 0u);
  out.colour.assign(static_cast<std::size_t>(n), -2);
  out.sequential.clear();
  out.overflow = 0;
  out.reused = 0;

  const bool sorted_previous = persistent && !previous_.empty();
  auto previousColour = [&](std::uint64_t ka, std::uint64_t kb) -> int {
    const auto it = std::lower_bound(previous_.begin(), previous_.end(), PairColour{ka, kb, 0},
                                     [](const PairColour& x, const PairColour& y) {
                                       return x.key_a < y.key_a || (x.key_a == y.key_a && x.key_b < y.key_b);
                                     });
    if (it != previous_.end() && it->key_a == ka && it->key_b == kb) return it->colour;
    return -1;
  };

  // Greedy pass in manifold order (serial: the colouring must not depend on the thread count).
  std::int64_t last_ka = -1, last_kb = -1;
  int last_pair_colour = -1;
  for (std::int64_t m = 0; m < n; ++m) {
    const auto mi = static_cast<std::size_t>(m);
    if (in.mode[mi] == ManifoldMode::Skip) continue;
    if (in.mode[mi] == ManifoldMode::Sequential) {
      out.colour[mi] = -1;
      out.sequential.push_back(m);
      continue;
    }
    const std::int64_t a = in.body_a[mi], b = in.body_b[mi];
    const bool ca = in.body_counts[static_cast<std::size_t>(a)] != 0;
    const bool cb = in.body_counts[static_cast<std::size_t>(b)] != 0;
    const std::uint32_t used = (ca ? bits_[static_cast<std::size_t>(a)] : 0u) |
                               (cb ? bits_[static_cast<std::size_t>(b)] : 0u);
    int c = -1;
    if (sorted_previous) {
      // Consecutive manifolds of one pair (several convex pieces) share one look-up.
      int p;
      if (static_cast<std::int64_t>(in.key_a[mi]) == last_ka && static_cast<std::int64_t>(in.key_b[mi]) == last_kb) {
        p = last_pair_colour;
      } else {
        p = previousColour(in.key_a[mi], in.key_b[mi]);
        last_ka = static_cast<std::int64_t>(in.key_a[mi]);
        last_kb = static_cast<std::int64_t>(in.key_b[mi]);
        last_pair_colour = p;
      }
      if (p >= 0 && (used & (1u << p)) == 0) {
        c = p;
        ++out.reused;
      }
    }
    if (c < 0) c = lowestFreeColour(used);
    if (c < 0) {   // overflow colour: solved in order with the vessel's constraints
      out.colour[mi] = -1;
      out.sequential.push_back(m);
      ++out.overflow;
      continue;
    }
    out.colour[mi] = static_cast<std::int8_t>(c);
    if (ca) bits_[static_cast<std::size_t>(a)] |= 1u << c;
    if (cb) bits_[static_cast<std::size_t>(b)] |= 1u << c;
  }

  // Group by colour: count, scan, fill (a stable counting sort keeps manifold order within a colour).
  std::int64_t counts[kMaxColours] = {};
  int colours = 0;
  for (std::int64_t m = 0; m < n; ++m) {
    const int c = out.colour[static_cast<std::size_t>(m)];
    if (c < 0) continue;
    ++counts[c];
    colours = std::max(colours, c + 1);
  }
  out.colours = colours;
  out.colour_offset.assign(static_cast<std::size_t>(colours) + 1, 0);
  exclusiveScan(counts, colours, out.colour_offset.data());
  out.order.resize(static_cast<std::size_t>(out.colour_offset[static_cast<std::size_t>(colours)]));
  std::vector<std::int64_t> cursor(out.colour_offset.begin(), out.colour_offset.end());
  for (std::int64_t m = 0; m < n; ++m) {
    const int c = out.colour[static_cast<std::size_t>(m)];
    if (c < 0) continue;
    out.order[static_cast<std::size_t>(cursor[static_cast<std::size_t>(c)]++)] = m;
  }

  // Remember the colour of each pair for the next step (first manifold of a pair wins).
  previous_.clear();
  if (persistent) {
    previous_.reserve(static_cast<std::size_t>(n));
    for (std::int64_t m = 0; m < n; ++m) {
      const int c = out.colour[static_cast<std::size_t>(m)];
      if (c < 0) continue;
      previous_.push_back({in.key_a[static_cast<std::size_t>(m)], in.key_b[static_cast<std::size_t>(m)],
                           static_cast<std::int8_t>(c)});
    }
    const auto less = [](const PairColour& x, const PairColour& y) {
      return x.key_a < y.key_a || (x.key_a == y.key_a && x.key_b < y.key_b);
    };
    // Contacts usually arrive sorted by pair already; sort only when they do not.
    if (!std::is_sorted(previous_.begin(), previous_.end(), less))
      std::stable_sort(previous_.begin(), previous_.end(), less);
  }
}

bool colouringIsValid(const ColouringInput& in, const Colouring& out) {
  std::vector<int> owner(in.body_counts.size(), -1);   // per body: last colour that used it
  for (int c = 0; c < out.colours; ++c) {
    for (std::int64_t k = out.colour_offset[static_cast<std::size_t>(c)];
         k < out.colour_offset[static_cast<std::size_t>(c) + 1]; ++k) {
      const auto m = static_cast<std::size_t>(out.order[static_cast<std::size_t>(k)]);
      if (out.colour[m] != c || in.mode[m] != ManifoldMode::Colour) return false;
      for (std::int64_t body : {in.body_a[m], in.body_b[m]}) {
        const auto bi = static_cast<std::size_t>(body);
        if (!in.body_counts[bi]) continue;
        if (owner[bi] == c) return false;
        owner[bi] = c;
      }
    }
  }
  // Every manifold is in exactly one place.
  std::int64_t placed = static_cast<std::int64_t>(out.order.size() + out.sequential.size());
  std::int64_t expected = 0;
  for (ManifoldMode md : in.mode) expected += md != ManifoldMode::Skip;
  return placed == expected;
}

}  // namespace icetank
