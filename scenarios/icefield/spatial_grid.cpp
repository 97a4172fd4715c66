#include "scenarios/icefield/spatial_grid.hpp"

#include <algorithm>
#include <cmath>

namespace icetank::icefield {

UniformBoxGrid::UniformBoxGrid(const Aabb2& domain, double cell_m, std::int64_t max_cells) : domain_(domain) {
  const double w = std::max(domain.width(), 1e-12), h = std::max(domain.height(), 1e-12);
  cell_m_ = std::max(cell_m, 1e-12);
  // Enlarge the cells until their number fits (a tiny cell size must not exhaust memory).
  while (std::ceil(w / cell_m_) * std::ceil(h / cell_m_) > static_cast<double>(max_cells)) cell_m_ *= 1.5;
  nx_ = std::max(1, static_cast<int>(std::ceil(w / cell_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(h / cell_m_)));
  inv_cell_ = 1.0 / cell_m_;
  head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
}

int UniformBoxGrid::cellX(double x) const {
  const double c = std::floor((x - domain_.x_min) * inv_cell_);
  return c < 0 ? 0 : (c >= nx_ ? nx_ - 1 : static_cast<int>(c));
}

int UniformBoxGrid::cellY(double y) const {
  const double c = std::floor((y - domain_.y_min) * inv_cell_);
  return c < 0 ? 0 : (c >= ny_ ? ny_ - 1 : static_cast<int>(c));
}

void UniformBoxGrid::insert(std::uint32_t id, const Aabb2& box) {
  if (id >= box_.size()) {
    box_.resize(id + 1);
    stamp_.resize(id + 1, 0u);
  }
  box_[id] = box;
  const int i0 = cellX(box.x_min), i1 = cellX(box.x_max);
  const int j0 = cellY(box.y_min), j1 = cellY(box.y_max);
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      std::int32_t& head = head_[static_cast<std::size_t>(j) * nx_ + i];
      next_.push_back(head);
      entry_id_.push_back(id);
      head = static_cast<std::int32_t>(next_.size()) - 1;
    }
  }
}

}  // namespace icetank::icefield
