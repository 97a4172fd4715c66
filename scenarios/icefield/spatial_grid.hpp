#pragma once
// Uniform grid of bounding boxes for the placement loops of the ice field generators (Metrikin Sec. 4.3.2
// checks a candidate floe against "any of the previously added polygons"; a scan of all of them would make
// the generation O(N^2)). Each placed floe's box is entered in every cell it covers; a query visits only the
// cells under the candidate's box, so a test costs O(floes per cell) whatever the field size.
//
// Entries are intrusive singly linked lists (one head per cell, one `next` per entry) in flat vectors, so
// inserting a floe allocates nothing beyond amortised vector growth. A per-floe stamp makes sure a floe
// that covers several cells is tested once per query. Queries are not thread-safe (the stamps are shared);
// the generators that use the grid place floes one after the other, as the paper's algorithm does.
#include "scenarios/icefield/convex_polygon.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace icetank::icefield {

class UniformBoxGrid {
 public:
  // Grid over `domain` [m] with square cells of about `cell_m` [m] (enlarged if more than `max_cells` cells
  // would be needed). Boxes reaching outside the domain are entered in the border cells.
  UniformBoxGrid(const Aabb2& domain, double cell_m, std::int64_t max_cells = std::int64_t(1) << 24);

  // Enters item `id` (ids are dense: 0, 1, 2, ... in any order) with its box.
  void insert(std::uint32_t id, const Aabb2& box);

  // Calls test(id) for each distinct entered item whose box overlaps `box` (closed boxes); returns true at
  // the first test that returns true (the exact check, e.g. the SAT polygon test), false if none does.
  template <class Test>
  bool anyOverlap(const Aabb2& box, const Test& test) const {
    if (++query_ == 0) {   // stamp wrap-around: clear once every 2^32 queries
      std::fill(stamp_.begin(), stamp_.end(), 0u);
      query_ = 1;
    }
    const int i0 = cellX(box.x_min), i1 = cellX(box.x_max);
    const int j0 = cellY(box.y_min), j1 = cellY(box.y_max);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        for (std::int32_t e = head_[static_cast<std::size_t>(j) * nx_ + i]; e >= 0; e = next_[e]) {
          const std::uint32_t id = entry_id_[e];
          if (stamp_[id] == query_) continue;
          stamp_[id] = query_;
          if (boxesOverlap(box, box_[id]) && test(id)) return true;
        }
      }
    }
    return false;
  }

  int cellsX() const { return nx_; }           // cell count along x
  int cellsY() const { return ny_; }           // cell count along y
  double cellSize() const { return cell_m_; }  // [m]
  std::int64_t entries() const { return static_cast<std::int64_t>(next_.size()); }   // (item, cell) pairs

 private:
  int cellX(double x) const;
  int cellY(double y) const;

  Aabb2 domain_;
  double cell_m_ = 1, inv_cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::int32_t> head_;       // per cell: first entry, -1 when empty
  std::vector<std::int32_t> next_;       // per entry: next entry of the same cell
  std::vector<std::uint32_t> entry_id_;  // per entry: the item
  std::vector<Aabb2> box_;               // per item
  mutable std::vector<std::uint32_t> stamp_;   // per item: last query that visited it
  mutable std::uint32_t query_ = 0;
};

}  // namespace icetank::icefield
