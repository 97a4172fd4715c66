#include "fracture/sheet_loads.hpp"

#include "kernels/buffer.hpp"
#include "kernels/math/constants.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace icetank {

namespace {
// Below this vertical component a contact pushes on the sheet's edge in its plane, which does not bend it.
constexpr double kMinVerticalNormal = 0.05;
// The limit is set this much above P_b so that a contact at its limit passes the fracture test's ">= sigma_f"
// despite rounding in the sum of the patch force.
constexpr double kBreakMargin = 1e-3;
}  // namespace

double sheetBreakingLoad_N(const PlateProperties& plate, double sigma_f_Pa, double load_radius_m, int min_wedges,
                           int max_wedges) {
  // Both stresses are linear in the load: P_b is sigma_f over the largest stress per newton's inverse.
  const double reference_N = 1e5;
  double load_N = sigma_f_Pa * reference_N / edgeStress_Pa(plate, reference_N, load_radius_m);
  for (int n = min_wedges; n <= max_wedges; ++n) {
    const double wedge_Pa = wedgeMaxStress_Pa(plate, reference_N / n, kPi / n, load_radius_m);
    load_N = std::max(load_N, sigma_f_Pa * reference_N / wedge_Pa);
  }
  return load_N;
}

void addSheetLoadPatches(const World& world, ContactBuffers& contacts, CrushingPatches& patches,
                         const FractureSettings& settings, double dt_s) {
  if (world.level_ice.empty() || !settings.enabled) return;
  // Sheet index of each rigid body (-1: not a sheet).
  std::vector<std::int32_t> sheet_of(world.bodies.size(), -1);
  for (std::size_t k = 0; k < world.level_ice.size(); ++k) sheet_of[world.level_ice[k].body] = static_cast<std::int32_t>(k);
  const auto sheetIndex = [&](BodyHandle h) {
    return isRigid(h) && handleIndex(h) < sheet_of.size() ? sheet_of[handleIndex(h)] : -1;
  };
  // Serial over manifolds, in contact order (deterministic patch numbering); the work is in the few
  // floe-sheet pairs, and a scene without level ice returned above.
  std::int64_t m = 0;
  while (m < contacts.manifold_count) {
    const std::int64_t begin = contacts.manifold_offset(m);
    const BodyHandle a = contacts.body_a(begin), b = contacts.body_b(begin);
    // All consecutive manifolds of this body pair (one per convex piece pair) make one patch.
    std::int64_t m_end = m + 1;
    while (m_end < contacts.manifold_count && contacts.body_a(contacts.manifold_offset(m_end)) == a &&
           contacts.body_b(contacts.manifold_offset(m_end)) == b)
      ++m_end;
    const std::int64_t end = contacts.manifold_offset(m_end);
    m = m_end;
    const std::int32_t sheet = sheetIndex(a) >= 0 ? sheetIndex(a) : sheetIndex(b);
    const BodyHandle floe = sheetIndex(a) >= 0 ? b : a;
    if (sheet < 0 || isRigid(floe) || end <= begin) continue;
    const double sign = sheetIndex(a) >= 0 ? 1.0 : -1.0;   // normal from a to b; we want sheet -> floe
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(), point_m = Eigen::Vector3d::Zero();
    for (std::int64_t c = begin; c < end; ++c) {
      normal += sign * load3(contacts.normal, c);
      point_m += 0.5 * (load3(contacts.point_a_m, c) + load3(contacts.point_b_m, c));
    }
    const double n_len = normal.norm();
    if (!(n_len > 0)) continue;
    normal /= n_len;
    point_m /= static_cast<double>(end - begin);
    const double n_z = std::abs(normal.z());
    if (n_z < kMinVerticalNormal) continue;

    const LevelIce& ice = world.level_ice[static_cast<std::size_t>(sheet)];
    const IceMaterial material = ice.material < world.ice_materials.size() ? world.ice_materials[ice.material]
                                                                             : IceMaterial{};
    const PlateProperties plate = plateProperties(ice.thickness_m, material.youngs_modulus_Pa, material.poisson_ratio,
                                                  world.env.water_density_kgpm3, world.env.gravity_mps2.norm());
    const double h_piece_m = world.floes.thickness_m(static_cast<std::int64_t>(handleIndex(floe)));
    const double area_m2 = h_piece_m * h_piece_m;
    const double breaking_N =
        (1 + kBreakMargin) * sheetBreakingLoad_N(plate, ice.sigma_f_Pa, loadRadius_m(area_m2), settings.min_wedges,
                                                 settings.max_wedges);
    const std::int32_t count = static_cast<std::int32_t>(end - begin);
    const double limit_Ns = dt_s * breaking_N / (count * n_z);

    CrushingPatch p;
    p.ice = rigidHandle(ice.body);
    p.level_ice = sheet;
    p.area_m2 = area_m2;
    p.contact_area_m2 = area_m2;
    p.width_m = h_piece_m;
    p.normal = normal;   // from the sheet into the floe that loads it (the floe plays the hull's part)
    p.load_point_m = point_m;
    p.contact_count = count;
    p.impulse_limit_Ns = limit_Ns;
    const double r = 0.5 * h_piece_m;   // the square the load is spread over, for display
    p.polygon_m = {{point_m.x() - r, point_m.y() - r}, {point_m.x() + r, point_m.y() - r},
                   {point_m.x() + r, point_m.y() + r}, {point_m.x() - r, point_m.y() + r}};
    const std::int32_t id = static_cast<std::int32_t>(patches.patches.size());
    patches.patches.push_back(std::move(p));
    for (std::int64_t c = begin; c < end; ++c) {
      contacts.impulse_limit_Ns(c) = std::min(contacts.impulse_limit_Ns(c), limit_Ns);
      contacts.patch_id(c) = id;
    }
  }
}

}  // namespace icetank
