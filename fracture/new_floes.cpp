#include "fracture/new_floes.hpp"

#include "fracture/detail/cgal_polygons.hpp"
#include "fracture/detail/polygon_cleaning.hpp"
#include "kernels/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>

namespace icetank {

namespace fd = fracture_detail;

FinishedPieces finishPieces(const std::vector<Polygon2>& raw, const FractureThresholds& t) {
  FinishedPieces out;
  for (const Polygon2& r : raw) {
    Polygon2 p = r;
    if (signedArea(p) < 0) std::reverse(p.begin(), p.end());
    const double raw_area = std::abs(signedArea(p));
    out.raw_area_m2 += raw_area;
    const fd::CleaningResult cleaned = fd::cleanPolygon(p, t.cleaning_edge_m);
    const double area = cleaned.polygon.size() >= 3 ? std::abs(signedArea(cleaned.polygon)) : 0.0;
    if (cleaned.polygon.size() < 3 || area < t.flake_area_m2) {
      ++out.flakes_deleted;
      out.discarded_area_m2 += raw_area;
      continue;
    }
    std::vector<Polygon2> pieces;
    if (!isConvex(cleaned.polygon)) {
      const std::vector<Polygon2> parts = fd::convexPartition(cleaned.polygon);
      if (parts.empty()) {   // not simple even after rollback: no collision shape can be made
        ++out.flakes_deleted;
        out.discarded_area_m2 += raw_area;
        continue;
      }
      for (const Polygon2& part : parts)
        if (std::abs(signedArea(part)) >= t.triangle_area_m2) pieces.push_back(part);
    }
    out.polygons.push_back(cleaned.polygon);
    out.convex_pieces.push_back(std::move(pieces));
    out.kept_area_m2 += area;
    out.discarded_area_m2 += raw_area - area;
  }
  return out;
}

FloeSpec childFloeSpec(const Polygon2& outline, const std::vector<Polygon2>& pieces, const ParentState& parent,
                       double breakable_length_ratio) {
  FloeSpec s;
  s.outline_world_m = outline;
  s.convex_pieces_world_m = pieces;
  s.thickness_m = parent.thickness_m;
  s.density_kgpm3 = parent.density_kgpm3;
  s.sigma_f_Pa = parent.sigma_f_Pa;
  s.sigma_c_Pa = parent.sigma_c_Pa;
  s.material = parent.material;
  s.center_z_m = parent.center_of_mass_m.z();
  const Eigen::Vector2d c = centroid(outline);
  const Eigen::Vector3d r_new(c.x(), c.y(), parent.center_of_mass_m.z());
  s.velocity_mps = parent.velocity_mps + parent.angular_velocity_radps.cross(r_new - parent.center_of_mass_m);
  s.angular_velocity_radps = parent.angular_velocity_radps;
  s.parent_id = parent.id;
  s.generation = static_cast<std::uint16_t>(parent.generation + 1);
  const double h = parent.thickness_m;
  const bool breakable = std::abs(signedArea(outline)) > breakable_length_ratio * h * h;
  s.flags = (parent.flags & kFloeFromLevelIce) | (breakable ? static_cast<std::uint32_t>(kFloeBreakable) : 0u);
  return s;
}

}  // namespace icetank
