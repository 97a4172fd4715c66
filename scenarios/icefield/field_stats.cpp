// Statistics of a generated field: what the paper reports (achieved concentration and generation time,
// Sec. 4.3.2) plus floe count and size figures. Sums use the ordered reduction, so the figures are the
// same bits at any thread count.
#include "scenarios/icefield/ice_field.hpp"

#include "kernels/geometry/polygon.hpp"
#include "kernels/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace icetank {

namespace {
struct SizeAccumulator {
  double area_sum = 0, size_sum = 0;
  double area_min = std::numeric_limits<double>::infinity(), area_max = 0;
  std::int64_t count = 0;
};
}  // namespace

IceFieldStats computeIceFieldStats(const std::vector<FloeSpec>& floes, const std::vector<LevelIce>& level_ice,
                                   double region_area_m2, double target_concentration) {
  IceFieldStats s;
  s.target_concentration = target_concentration;
  s.region_area_m2 = region_area_m2;
  s.floe_count = static_cast<std::int64_t>(floes.size());
  s.level_ice_pieces = static_cast<std::int64_t>(level_ice.size());
  const SizeAccumulator acc = parallelReduceOrdered(
      "icetank::icefield::stats", static_cast<Index>(floes.size()), SizeAccumulator{},
      [&](Index b, Index e) {
        SizeAccumulator a;
        for (Index i = b; i < e; ++i) {
          const double area = std::abs(signedArea(floes[static_cast<std::size_t>(i)].outline_world_m));
          a.area_sum += area;
          a.size_sum += std::sqrt(area);
          a.area_min = std::min(a.area_min, area);
          a.area_max = std::max(a.area_max, area);
          ++a.count;
        }
        return a;
      },
      [](SizeAccumulator x, const SizeAccumulator& y) {
        x.area_sum += y.area_sum;
        x.size_sum += y.size_sum;
        x.area_min = std::min(x.area_min, y.area_min);
        x.area_max = std::max(x.area_max, y.area_max);
        x.count += y.count;
        return x;
      });
  double level_m2 = 0;
  for (const LevelIce& l : level_ice) level_m2 += std::abs(signedArea(l.outline_m));
  s.ice_area_m2 = acc.area_sum + level_m2;
  s.achieved_concentration = region_area_m2 > 0 ? s.ice_area_m2 / region_area_m2 : 0;
  s.target_reached = s.achieved_concentration >= target_concentration - 1e-3;
  if (acc.count > 0) {
    s.area_min_m2 = acc.area_min;
    s.area_max_m2 = acc.area_max;
    s.area_mean_m2 = acc.area_sum / acc.count;
    s.size_min_m = std::sqrt(acc.area_min);
    s.size_max_m = std::sqrt(acc.area_max);
    s.size_mean_m = acc.size_sum / acc.count;
  }
  return s;
}

std::string formatIceFieldStats(const IceFieldStats& s) {
  std::ostringstream o;
  o << std::setprecision(4);
  o << "ice field: concentration " << 100 * s.achieved_concentration << " % (target "
    << 100 * s.target_concentration << " %" << (s.target_reached ? ", reached" : ", NOT reached") << "), "
    << s.floe_count << " floes";
  if (s.level_ice_pieces > 0) o << ", " << s.level_ice_pieces << " level ice piece(s)";
  o << ", generated in " << s.generation_time_s << " s\n";
  if (s.floe_count > 0)
    o << "  floe size sqrt(area) min/mean/max " << s.size_min_m << " / " << s.size_mean_m << " / " << s.size_max_m
      << " m, area min/mean/max " << s.area_min_m2 << " / " << s.area_mean_m2 << " / " << s.area_max_m2 << " m^2\n";
  for (const std::string& n : s.notes) o << "  note: " << n << "\n";
  return o.str();
}

const char* iceFieldKindName(IceFieldSpec::Kind kind) {
  switch (kind) {
    case IceFieldSpec::Kind::None: return "none";
    case IceFieldSpec::Kind::Level: return "level";
    case IceFieldSpec::Kind::Random: return "random";
    case IceFieldSpec::Kind::Grid: return "grid";
    case IceFieldSpec::Kind::SizeDistributed: return "size_distributed";
    case IceFieldSpec::Kind::Dense: return "dense";
    case IceFieldSpec::Kind::File: return "file";
  }
  return "unknown";
}

}  // namespace icetank
