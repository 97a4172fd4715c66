#pragma once
// Crushing patches (Metrikin Sec. 5.2): for each floe touching the vessel, the polygons where the
// hull's waterline section at the floe's top plane overlaps the floe. The crushing constraint fills them and
// sets the impulse limits of the contacts associated with them; fracture reads them after the solve (the patch
// force f_ice is the sum of the associated contact impulses / dt).
#include "kernels/world/world.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace icetank {

struct CrushingPatch {
  BodyHandle ice = 0;                    // floe handle, or rigid handle of a level-ice body
  std::int64_t floe_index = -1;          // current floe index, -1 for level ice
  std::int32_t level_ice = -1;           // index into World::level_ice, -1 for floes
  bool may_fracture = true;              // false: a floe below the breakable size, crushing limit only
  std::vector<Eigen::Vector2d> polygon_m;   // overlap polygon, world xy, CCW
  double area_m2 = 0;                    // A_polygon: plan-view overlap on the ice's top-face plane
  double width_m = 0;                    // w: extent along the waterline (in-plane tangent of the normal)
  // The patch's load limit is gamma sigma_c contact_area_m2 (N p_lim / dt): A_contact = min(A / n_z, w h / n_h)
  // for the contact model, N A / max(0.05, n_z N) for the paper's (N counted as at least 1; docs/crushing.md).
  double contact_area_m2 = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();      // mean hull normal over the patch (Alg. 5), unit
  Eigen::Vector3d load_point_m = Eigen::Vector3d::Zero(); // vertical load application point (world)
  std::int32_t contact_count = 0;        // contacts associated with the patch (Sec. 5.2.2)
  double gamma = 1.0;                    // random factor in [0.5, 1]
  double impulse_limit_Ns = 0;           // p_lim per contact (Sec. 5.2.2; docs/crushing.md)
  // Filled after the solve:
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();     // f_ice: load on the ice from the hull, world
};

struct CrushingPatches {
  std::vector<CrushingPatch> patches;    // in a deterministic order (by ice handle, then section index)
  void clear() { patches.clear(); }
};

}  // namespace icetank
