#include "fracture/thresholds.hpp"

namespace icetank {

FractureThresholds scaledThresholds(double s) {
  FractureThresholds t{};
  t.flake_area_m2 = 2e-4 * s * s;
  t.cleaning_edge_m = 5e-3 * s;
  t.triangle_area_m2 = 1e-5 * s * s;
  t.vertex_guard_m = 1e-6 * s;
  t.crack_inset_m = 1e-4 * s;
  return t;
}

}  // namespace icetank
