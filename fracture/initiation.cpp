#include "fracture/initiation.hpp"

#include "fracture/detail/crack_geometry.hpp"
#include "kernels/math/constants.hpp"

#include <cmath>

namespace icetank {

namespace {
}

CrackInitiation initiateCrack(const Polygon2& outline, const PatchLoad& load, const PlateProperties& plate,
                              double sigma_f_Pa, int n_wedges, double crack_inset_m) {
  CrackInitiation c;
  // Only the vertical component breaks the floe (Sec. 5.5.1: in-plane splitting failure is not modelled).
  c.load_N = std::abs(load.force_N.z());
  c.load_radius_m = loadRadius_m(load.area_m2);
  c.n_wedges = n_wedges;
  c.wedge_angle_rad = kPi / static_cast<double>(n_wedges);
  if (c.load_N <= 0 || c.load_radius_m <= 0 || outline.size() < 3) return c;
  c.edge_stress_Pa = edgeStress_Pa(plate, c.load_N, c.load_radius_m);
  // Each of the N wedges of opening pi/N carries P/N of the semicircular load (PHYSICS.md §2).
  c.wedge_stress_Pa = wedgeMaxStress_Pa(plate, c.load_N / n_wedges, c.wedge_angle_rad, c.load_radius_m);
  c.bending_radius_m = bendingRadius_m(plate, c.load_radius_m);
  c.radial_crack = c.edge_stress_Pa >= sigma_f_Pa;
  if (!c.radial_crack) return c;

  const fracture_detail::BoundaryPoint bp = fracture_detail::closestBoundaryPoint(outline, load.load_point_m);
  c.start_edge = bp.edge;
  const Eigen::Vector2d n_xy(load.normal.x(), load.normal.y());
  if (n_xy.norm() > 1e-9) {
    c.n_break = -n_xy.normalized();
  } else {
    // A flat patch normal gives no direction: run into the ice, normal to the loaded edge (CCW: inward is left).
    const std::size_t n = outline.size();
    const Eigen::Vector2d e = outline[(static_cast<std::size_t>(bp.edge) + 1) % n] - outline[static_cast<std::size_t>(bp.edge)];
    c.n_break = Eigen::Vector2d(-e.y(), e.x()).normalized();
  }
  c.crack_start_m = bp.point_m - crack_inset_m * c.n_break;
  c.crack_angle_rad = fracture_detail::crackAngle_rad(c.n_break);
  return c;
}

}  // namespace icetank
