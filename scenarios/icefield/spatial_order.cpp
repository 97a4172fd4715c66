#include "scenarios/icefield/spatial_order.hpp"

#include <algorithm>
#include <numeric>

namespace icetank::icefield {

namespace {

// Spreads the low 21 bits of v so that bit k moves to bit 2k.
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

Eigen::Vector2d boxCentre(const FloeSpec& f) {
  Eigen::Vector2d lo = f.outline_world_m.front(), hi = lo;
  for (const Eigen::Vector2d& v : f.outline_world_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::uint64_t mortonCode2d(double x, double y, const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m) {
  constexpr double kCells = 2097151.0;   // 2^21 - 1
  const auto quantise = [&](double v, double lo, double hi) {
    const double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
    return static_cast<std::uint64_t>(std::clamp(t, 0.0, 1.0) * kCells);
  };
  return spreadBits(quantise(x, lo_m.x(), hi_m.x())) | spreadBits(quantise(y, lo_m.y(), hi_m.y())) << 1;
}

std::vector<std::size_t> spatialOrder(const std::vector<FloeSpec>& floes) {
  std::vector<std::size_t> order(floes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (floes.empty()) return order;
  std::vector<Eigen::Vector2d> centre(floes.size());
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  for (std::size_t i = 0; i < floes.size(); ++i) {
    centre[i] = boxCentre(floes[i]);
    lo = lo.cwiseMin(centre[i]);
    hi = hi.cwiseMax(centre[i]);
  }
  std::vector<std::uint64_t> code(floes.size());
  for (std::size_t i = 0; i < floes.size(); ++i) code[i] = mortonCode2d(centre[i].x(), centre[i].y(), lo, hi);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return code[a] < code[b]; });
  return order;
}

void sortSpatially(std::vector<FloeSpec>& floes, std::vector<Eigen::Vector2d>& per_floe) {
  const std::vector<std::size_t> order = spatialOrder(floes);
  std::vector<FloeSpec> sorted;
  sorted.reserve(floes.size());
  for (std::size_t k : order) sorted.push_back(std::move(floes[k]));
  floes.swap(sorted);
  if (per_floe.size() == order.size()) {
    std::vector<Eigen::Vector2d> p(per_floe.size());
    for (std::size_t k = 0; k < order.size(); ++k) p[k] = per_floe[order[k]];
    per_floe.swap(p);
  }
}

}  // namespace icetank::icefield
