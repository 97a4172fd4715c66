#pragma once
// Graph colouring of contact manifolds for the parallel Gauss-Seidel sweep (docs/architecture.md,
// "Parallelism and determinism"; the persistent colouring with an overflow colour follows Box2D v3's constraint graph).
//
// Two manifolds of one colour never share a body that counts (a dynamic body that is not mass-split), so all
// manifolds of a colour can be solved at the same time and the result does not depend on the schedule.
// Static and kinematic bodies never count: they take no impulses. Colours are assigned greedily, in manifold
// order, with one bit set per body and colour; a manifold whose bodies already use all kMaxColours colours,
// and every manifold asked to be sequential (the vessel's, which touches hundreds of floes), goes to the
// sequential part that is solved in order after the colours.
//
// Persistence: the colour each body pair had in the previous step is tried first, so that a settled field
// keeps its colours from step to step. Pairs are named by stable keys (floe ids, rigid indices), not by
// current indices, so fracture and compaction do not scramble them. Everything is serial and in manifold
// order: the colouring is the same at any thread count.
#include "kernels/state_stream.hpp"

#include <cstdint>
#include <vector>

namespace icetank {

inline constexpr int kMaxColours = 32;   // one bit per colour in a 32-bit mask per body

// What the colouring needs to know about one manifold.
enum class ManifoldMode : std::uint8_t {
  Colour = 0,       // colour it
  Sequential = 1,   // solve it in the sequential part (vessel contacts)
  Skip = 2          // no dynamic body: nothing to solve
};

struct ColouringInput {
  std::vector<std::int64_t> body_a, body_b;    // solver body indices per manifold
  std::vector<std::uint64_t> key_a, key_b;     // stable body keys per manifold (persistence)
  std::vector<ManifoldMode> mode;              // per manifold
  std::vector<std::uint8_t> body_counts;       // per solver body: 1 when it constrains the colouring
  std::int64_t manifolds() const { return static_cast<std::int64_t>(mode.size()); }
};

struct Colouring {
  int colours = 0;                             // colours in use (0..kMaxColours)
  std::vector<std::int64_t> colour_offset;     // colours+1 entries into `order`
  std::vector<std::int64_t> order;             // manifold indices grouped by colour, ascending in each
  std::vector<std::int64_t> sequential;        // manifold indices of the sequential part, ascending
  std::vector<std::int8_t> colour;             // per manifold: colour, -1 sequential, -2 skipped
  std::int64_t overflow = 0;                   // manifolds that found no free colour (in `sequential`)
  std::int64_t reused = 0;                     // manifolds that kept their colour of the previous step

  std::int64_t colourSize(int c) const { return colour_offset[c + 1] - colour_offset[c]; }
};

class GraphColouring {
 public:
  // Colours the manifolds of this step; with `persistent`, tries each pair's colour of the previous call.
  void colour(const ColouringInput& in, bool persistent, Colouring& out);
  // Forgets the colours of the previous step.
  void reset() { previous_.clear(); }
  // Checkpoints: the colours kept from the last step (they set the sweep order, hence the bits).
  void saveState(StateWriter& out) const {
    out.section("graph_colouring");
    out.putVector(previous_);
  }
  void loadState(StateReader& in) {
    in.section("graph_colouring");
    previous_ = in.getVector<PairColour>();
  }

 private:
  struct PairColour {
    std::uint64_t key_a, key_b;
    std::int8_t colour;
  };
  std::vector<PairColour> previous_;   // sorted by (key_a, key_b)
  std::vector<std::uint32_t> bits_;    // per solver body: colours in use
};

// True when no colour holds two manifolds that share a counting body (the tests' brute-force check).
bool colouringIsValid(const ColouringInput& in, const Colouring& out);

}  // namespace icetank
