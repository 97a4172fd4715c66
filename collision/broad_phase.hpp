#pragma once
// Broad phase (Metrikin 2014, Sec. 5.1, first step): all pairs of bodies whose axis-aligned bounding boxes
// overlap, for fields of up to 10^6 floes, in parallel and in a deterministic order.
//
// Floes go into a uniform 2D grid (xy) by the centre of their AABB; the cell size is a fraction of the
// largest AABB extent among "small" floes, and a query scans the cells within half that extent of its box
// (row by row, each row one contiguous run of the cell-sorted entries). Each floe-floe pair is found exactly
// once, by its lower index. Floes much larger than the typical floe ("big": a level-ice
// remnant, a giant floe) and all rigid bodies (vessel pieces, walls, level-ice pieces) are not inserted:
// their AABBs are queried against the grid, so one large body does not blow up the cell size.
//
// Output convention: BodyPair{a, b} with a < b as handle values. Floe-floe: two floe indices. Floe-rigid:
// a = floe handle, b = rigid handle (the rigid bit makes it larger). Rigid-rigid: lower body index first.
// Pairs are sorted by (a, b) and unique, identical at any thread count. Each chunk of floes writes its pairs
// into a fixed-capacity row of a View, sized from the last call's largest chunk (an overflowed chunk runs
// again after the rows grow; kernels/buffer.hpp); the cell table is Views. Buffers are members and keep their
// capacity, so once the field settles no step reallocates.
//
// Enlarged boxes (Options::margin_per_extent > 0; docs/collision.md "Enlarged boxes"; the fat AABBs of Box2D's
// dynamic tree): the grid and the floe-floe pairs use, per floe, its AABB grown by the margin, and the pose
// the floe had when that box was made. A floe is refreshed (a new box, a new query) only when its vertices
// may have left its box: when |p - p0| + 2 |q - q0| r may exceed the margin (r its bounding radius; |q - q0|
// bounds the rotation: |R v - R0 v| = 2 sin(theta/2) |v| <= 4 sin(theta/4) |v| = 2 |q - q0| |v|). Pairs of
// two floes that were not refreshed are kept from the last call; the refreshed floes query the grid. The
// result is the set of pairs whose enlarged boxes overlap (a superset of the AABB pairs: the narrow phase
// finds no contact in the extra ones), the same whatever the refresh history, so the results do not depend
// on the margin (tests/scenarios/test_broad_phase_options.cpp). Every box, margin 0 too, also reaches twice
// the narrow phase's contact-breaking distance beyond the AABB, and so does every rigid piece's box
// (kBoxReach_m, collision/detail/broad_phase_kernels.hpp). The grid is
// rebuilt when many floes were refreshed, when the floe set changed (FloeBuffers::layoutStamp()) or when too
// many floes drifted out of their cells; in between, a refreshed floe is updated in place in its cell, or, if
// its centre left its cell by more than the grid's drift allowance or its box outgrew the grid's reach,
// handled as a big floe.
// Margin 0 (the default of Options) refreshes every floe every call: the plain AABB broad phase.
// Rigid AABBs are computed here per collision piece (a vessel's overall box would catch many floes no piece
// touches), every call.
#include "kernels/types/scenario.hpp"
#include "kernels/buffer.hpp"
#include "kernels/world/world.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace icetank {

// A candidate pair for the narrow phase; a < b (see the header comment for the convention).
struct BodyPair {
  BodyHandle a = 0;
  BodyHandle b = 0;
  friend bool operator<(const BodyPair& x, const BodyPair& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; }
  friend bool operator==(const BodyPair& x, const BodyPair& y) { return x.a == y.a && x.b == y.b; }
};

// The pairs as the narrow phase's kernel bodies read them: a View of the pairs (extent = count) that does
// not own them (it views BroadPhase's pair View, or a caller's vector), so copies of it into a launch cost no
// reference counting; valid while its owner is unchanged (BroadPhase: until its next findPairs).
using PairView = Kokkos::View<const BodyPair*, Kokkos::MemoryUnmanaged>;
inline PairView pairView(const std::vector<BodyPair>& pairs) { return PairView(pairs.data(), pairs.size()); }

// World AABB of one collision piece of a rigid body (level ice: the prism of piece k of its sheet).
struct PieceAabb {
  Eigen::Vector3d min_m, max_m;
};

// Number of collision pieces of rigid body `body` (level ice: the convex pieces of its sheet).
std::size_t rigidPieceCount(const World& world, std::size_t body);
// AABB of piece k of rigid body `body` at its current pose [m].
PieceAabb rigidPieceAabb(const World& world, std::size_t body, std::size_t k);
// Index into World::level_ice of the sheet whose body is `body`, or -1.
int levelIceOfBody(const World& world, std::size_t body);

class BroadPhase {
 public:
  struct Options {
    // A floe whose AABB extent exceeds this multiple of the mean extent is "big" (queried, not inserted).
    double big_floe_factor = 4.0;
    // Always use the sorted-keys cell table (else a dense table is used when the grid is compact).
    bool force_sorted_cells = false;
    // Cell edge = largest small-floe extent / this. Finer cells scan fewer non-overlapping floes per query
    // (rows are contiguous runs, so the row count, not the cell count, is the overhead); perf/RESULTS.md.
    int cells_per_extent = 2;
    // Pairs per chunk slot before the first call has measured any (-1: 4 per floe of a chunk; slack is added
    // either way). Tests set it small to exercise the overflow re-run; results never depend on it.
    std::int64_t first_slot_pairs = -1;
    // Growth of the floes' boxes (header comment), as a fraction of the floes' mean AABB extent when the
    // floe set was last changed (so the same at model and at full scale); 0: every floe refreshed every call.
    double margin_per_extent = 0;
  };

  BroadPhase() = default;
  explicit BroadPhase(const Options& options) : options_(options) {}
  // The options a scenario sets (<broad_phase_*> of <simulation>, docs/scenario.md).
  static Options optionsFrom(const SimulationSettings& simulation);

  // All overlapping pairs, sorted by (a, b) (see the header comment), in a View of the broad phase's own
  // buffer: valid until the next call.
  PairView findPairs(const World& world);
  // The same copied into `pairs` (tests and tools that keep or edit the list).
  void findPairs(const World& world, std::vector<BodyPair>& pairs);

  double cellSize_m() const { return grid_.cell_m; }            // grid cell edge of the last call [m]
  std::int64_t bigFloeCount() const { return static_cast<std::int64_t>(big_.size()); }  // last call
  bool usedDenseCells() const { return grid_.dense; }           // last call's cell table kind
  // Calls so far in which a chunk's pairs overflowed its slot and the chunk ran again (tests).
  std::int64_t overflowReruns() const { return overflow_reruns_; }
  // Bytes held by the broad phase's buffers per floe of the last call (for the performance figures).
  double bytesPerFloe() const;
  // Of the last call: floes whose box was refreshed, and whether the grid and all pairs were rebuilt.
  std::int64_t refreshedFloes() const { return n_refreshed_; }
  bool rebuiltAll() const { return rebuilt_all_; }
  // Calls so far that rebuilt the grid and every pair (the first call, a changed floe set, many refreshes).
  std::int64_t fullRebuilds() const { return full_rebuilds_; }
  // How far the boxes reach beyond the AABBs [m]: the margin (fixed from a change of the floe set to the
  // next) plus twice the narrow phase's contact-breaking distance (2e-10 m, broad_phase.cpp).
  double boxGrowth_m() const;
  // The enlarged box of floe i of the last call [m] (tests: the pairs are the overlaps of these).
  void enlargedBox(std::int64_t i, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const {
    lo = load3(box_lo_, i);
    hi = load3(box_hi_, i);
  }

 public:
  // A small floe in the cell table, with its xy AABB rounded outwards to float: the query scans these
  // contiguously and reads the exact double box only for the few that pass.
  struct CellEntry {
    std::uint64_t cell;
    std::uint32_t floe;
    float min_x, min_y, max_x, max_y;
  };
  // The cell table and the grid as a kernel body reads them: Views and numbers, held by value (the grid
  // queries in broad_phase.cpp are free ICETANK_KERNEL functions of it).
  struct Grid {
    Buffer<CellEntry> entries;          // [0, n_entries): small floes sorted by (cell, floe)
    Buffer<std::uint32_t> cell_begin;   // dense table: ncells + 1 offsets into entries
    Buffer<std::uint64_t> cell_keys;    // sorted table: [0, n_keys) unique cells ...
    Buffer<std::int64_t> cell_key_begin;   // ... and their offsets (+1 sentinel)
    Vec3Buffer lo, hi;                  // the floes' enlarged boxes [m]
    std::int64_t n_entries = 0, n_keys = 0, nx = 1, ny = 1;
    double origin_x = 0, origin_y = 0, cell_m = 1, max_small_m = 1;   // [m]
    // How far an entry's box centre may lie outside its cell [m]: 0 when the grid was just built, the drift
    // allowance in the calls that update it in place (a query widens its reach by it).
    double drift_m = 0;
    bool dense = true;
  };

 private:
  template <class BoxView>
  static CellEntry makeEntry(std::uint64_t cell, std::int64_t i, const BoxView& lo, const BoxView& hi);
  std::int64_t refreshBoxes(const World& world, bool all);   // returns the refreshed count
  double meanBoxExtent_m(std::int64_t n) const;
  void chooseGrid(const World& world);
  void buildCells(const World& world);
  bool updateCellsInPlace();   // false: too many floes left their cells (rebuild the grid)
  Grid grid() const;
  std::int64_t floeFloePairs(const World& world);  // into main_; returns the count
  std::int64_t updateFloeFloePairs();              // main_ from the last call's and the refreshed floes' pairs
  void largeBodyPairs(const World& world);

  Options options_;
  std::int64_t n_floes_ = 0;
  // Enlarged boxes (header comment): per floe, its box and the pose it was made at; valid while the floe
  // set is the one of layout_stamp_ (have_boxes_).
  Vec3Buffer box_lo_, box_hi_;                // [m]
  Vec3Buffer ref_position_m_;
  QuatBuffer ref_orientation_;
  Buffer<std::uint8_t> refreshed_;            // per floe: refreshed this call
  Buffer<std::uint32_t> refreshed_small_;     // refreshed floes in the grid, ascending [0, n_refreshed_small_)
  Buffer<std::uint32_t> entry_of_;            // per floe in the grid: its index in grid_.entries
  std::int64_t n_refreshed_ = 0, n_refreshed_small_ = 0, n_refreshed_in_grid_ = 0, n_main_ = 0, full_rebuilds_ = 0;
  std::uint64_t layout_stamp_ = 0;
  double margin_m_ = 0;
  bool have_boxes_ = false, rebuilt_all_ = false;
  // The incremental pair update's buffers: the refreshed floes' new pairs (count, scan, fill), the kept
  // pairs' counts per chunk of the last call's pairs, and the output the merge writes (swapped with main_).
  Buffer<BodyPair> fresh_, main_next_;
  Buffer<std::int64_t> fresh_counts_, kept_counts_, fresh_begin_;
  // The cell table and its geometry, rebuilt when the pairs are (Views grown geometrically); grid() hands a
  // kernel a copy by value with the floes' boxes added.
  Grid grid_;
  // Per-floe Views, grown geometrically and rebuilt with the grid; floes that leave their cells in between
  // become big (is_big_ and big_).
  Buffer<std::uint8_t> is_big_;               // per floe
  std::vector<std::uint32_t> big_;            // indices of big floes, ascending (host: few)
  Buffer<std::uint64_t> floe_cell_;           // per floe: cell key of its box centre when the grid was built
  // Per chunk of floes, a fixed-size slot for its floe-floe pairs (row c), sorted; sized between launches.
  using PairSlots = Kokkos::View<BodyPair**, Kokkos::LayoutRight>;
  PairSlots chunk_slots_;
  Buffer<std::int64_t> chunk_counts_;         // per chunk: its pair count, then (scanned) its offset; +1 total
  std::int64_t max_chunk_pairs_ = 0;          // largest chunk count of the last call (sizes the next slots)
  std::vector<std::int64_t> overflowed_;             // chunks whose pairs did not fit their slot (host, between launches)
  std::int64_t overflow_reruns_ = 0;          // calls that re-ran overflowed chunks
  // Floe-floe pairs of small floes, sorted (the gather writes them), and their merge with extra_ (a serial
  // host merge between launches); Views grown geometrically, on the host between launches.
  Buffer<BodyPair> main_, merged_;
  std::vector<BodyPair> extra_;  // pairs involving big floes or rigid bodies (host: few)
};

}  // namespace icetank
