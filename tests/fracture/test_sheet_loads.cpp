// Loads of floes on the level ice (fracture/sheet_loads.hpp): the breaking load against the plate formulas
// it is built from, the patches and limits of floe-sheet contacts, and the end-to-end break: a piece pressed
// down on the sheet's edge at the limit breaks the sheet in the fracture stage.
#include <catch2/catch.hpp>

#include "fracture/plate_formulas.hpp"
#include "fracture/sheet_loads.hpp"
#include "kernels/buffer.hpp"
#include "kernels/types/scenario.hpp"
#include "rectangular_sheet.hpp"
#include "solver/crushing_constraint.hpp"
#include "kernels/math/constants.hpp"

#include <cmath>

using namespace icetank;

namespace {
constexpr double kH = 0.8, kSigmaF = 5e5, kDt = 0.02;

// Water, one material, a level ice sheet 0 < x < 200, |y| < 30 (rigid body 0) and one piece of thickness kH.
World makeWorld() {
  World w;
  w.env.water_density_kgpm3 = 1025;
  w.env.gravity_mps2 = Eigen::Vector3d(0, 0, -9.81);
  w.ice_materials = {IceMaterial{900, 5e9, 0.3}};
  RigidBody body;
  body.role = BodyRole::LevelIce;
  w.bodies.push_back(body);
  w.level_ice.push_back(test::rectangularSheet(kH, kSigmaF));
  FloeSpec piece;
  piece.outline_world_m = {{-2, -1}, {0.5, -1}, {0.5, 1}, {-2, 1}};
  piece.thickness_m = kH;
  w.floes.append({piece});
  return w;
}

// One manifold of `n` contacts between a and b with the given normal (a -> b), at x = 0.2, on the sheet's top.
void addManifold(ContactBuffers& c, BodyHandle a, BodyHandle b, const Eigen::Vector3d& normal, int n) {
  const std::int64_t first = c.size();
  c.resize(first + n);
  for (std::int64_t i = first; i < first + n; ++i) {
    c.body_a(i) = a;
    c.body_b(i) = b;
    const Eigen::Vector3d p(0.2, 0.3 * static_cast<double>(i - first), 0.1);
    store3(c.point_a_m, i, p);
    store3(c.point_b_m, i, p);
    store3(c.normal, i, normal.normalized());
    store3(c.tangent1, i, Eigen::Vector3d::UnitY());
    store3(c.tangent2, i, normal.normalized().cross(Eigen::Vector3d::UnitY()));
    c.impulse_limit_Ns(i) = kUnlimitedImpulse;
    c.patch_id(i) = -1;
    c.pair_kind(i) = static_cast<std::uint8_t>(ContactPair::IceBoundary);
    c.impulse_normal_Ns(i) = c.impulse_tangent1_Ns(i) = c.impulse_tangent2_Ns(i) = 0;
  }
  const std::int64_t m = c.manifold_count;
  Kokkos::resize(c.manifold_offset, static_cast<std::size_t>(m + 2));
  c.manifold_offset(m) = first;
  c.manifold_offset(m + 1) = first + n;
  c.manifold_count = m + 1;
}

PlateProperties plate() { return plateProperties(kH, 5e9, 0.3, 1025, 9.81); }
}  // namespace

TEST_CASE("The sheet's breaking load is where the last of the radial and wedge criteria is reached",
          "[fracture][sheet_loads]") {
  const double a_m = loadRadius_m(kH * kH);
  const double p_b = sheetBreakingLoad_N(plate(), kSigmaF, a_m, 3, 5);
  // Oracle: the stress formulas of PHYSICS.md §1 and §2 evaluated at P_b (all at least sigma_f, one equal)
  // and just below it (one of them below sigma_f).
  double lowest_ratio = edgeStress_Pa(plate(), p_b, a_m) / kSigmaF;
  for (int n = 3; n <= 5; ++n)
    lowest_ratio = std::min(lowest_ratio, wedgeMaxStress_Pa(plate(), p_b / n, kPi / n, a_m) / kSigmaF);
  CHECK(lowest_ratio == Approx(1.0).epsilon(1e-12));
  // Scale: sigma_f h^2 sets it (about 0.2-2 of it for these plates).
  CHECK(p_b > 0.2 * kSigmaF * kH * kH);
  CHECK(p_b < 2.0 * kSigmaF * kH * kH);
}

TEST_CASE("Floe-sheet contacts that bend the sheet get a patch and the breaking-load limit", "[fracture][sheet_loads]") {
  World w = makeWorld();
  const FractureSettings settings = fractureSettingsFrom(IceProperties{});
  ContactBuffers c;
  // Manifold 0: the piece (a) pressed down onto the sheet (b): normal from a to b points down-forward.
  addManifold(c, floeHandle(0), rigidHandle(0), Eigen::Vector3d(0.4, 0, -0.9), 3);
  // Manifold 1: the piece pushing the sheet's edge horizontally: no bending, left alone.
  addManifold(c, rigidHandle(0), floeHandle(0), Eigen::Vector3d(-1, 0, 0), 2);
  CrushingPatches patches;
  addSheetLoadPatches(w, c, patches, settings, kDt);
  REQUIRE(patches.patches.size() == 1);
  const CrushingPatch& p = patches.patches[0];
  CHECK(p.level_ice == 0);
  CHECK(p.ice == rigidHandle(0));
  CHECK(p.contact_count == 3);
  // Normal from the sheet into the piece (up and back).
  CHECK((p.normal - Eigen::Vector3d(-0.4, 0, 0.9).normalized()).norm() < 1e-12);
  const double p_b = sheetBreakingLoad_N(plate(), kSigmaF, loadRadius_m(kH * kH), 3, 5);
  const double n_z = Eigen::Vector3d(0.4, 0, -0.9).normalized().z();
  for (std::int64_t i = 0; i < 3; ++i) {
    CHECK(c.patch_id(i) == 0);
    CHECK(c.impulse_limit_Ns(i) == Approx(kDt * p_b * 1.001 / (3 * std::abs(n_z))).epsilon(1e-12));
  }
  for (std::int64_t i = 3; i < 5; ++i) {
    CHECK(c.patch_id(i) == -1);
    CHECK(c.impulse_limit_Ns(i) == kUnlimitedImpulse);
  }
  // No level ice, nothing to do.
  World open = makeWorld();
  open.level_ice.clear();
  CrushingPatches none;
  addSheetLoadPatches(open, c, none, settings, kDt);
  CHECK(none.patches.empty());
}

TEST_CASE("A piece pressing the sheet at its limit breaks it; below every criterion's load it does not",
          "[fracture][sheet_loads]") {
  const FractureSettings settings = fractureSettingsFrom(IceProperties{});
  const double a_m = loadRadius_m(kH * kH);
  const double p_b = sheetBreakingLoad_N(plate(), kSigmaF, a_m, 3, 5);
  // The smallest load at which any one criterion is met (each stress is linear in the load).
  double p_min = kSigmaF * 1e5 / edgeStress_Pa(plate(), 1e5, a_m);
  for (int n = 3; n <= 5; ++n) p_min = std::min(p_min, kSigmaF * 1e5 / wedgeMaxStress_Pa(plate(), 1e5 / n, kPi / n, a_m));
  for (const double fraction : {1.0, 0.99 * p_min / (1.001 * p_b)}) {
    INFO("fraction of the limit " << fraction);
    World w = makeWorld();
    ContactBuffers c;
    addManifold(c, floeHandle(0), rigidHandle(0), Eigen::Vector3d(0.4, 0, -0.9), 3);
    CrushingPatches patches;
    addSheetLoadPatches(w, c, patches, settings, kDt);
    REQUIRE(patches.patches.size() == 1);
    // What the solver gives when the contacts sit at (a fraction of) their limit.
    for (std::int64_t i = 0; i < 3; ++i) c.impulse_normal_Ns(i) = fraction * c.impulse_limit_Ns(i);
    accumulatePatchForces(c, kDt, patches);
    CHECK(-patches.patches[0].force_N.z() == Approx(fraction * 1.001 * p_b).epsilon(1e-12));   // down on the sheet
    const FractureResult r = computeFractures(w, patches, settings, kDt, 5, 11);
    if (fraction == 1.0) {
      REQUIRE(r.events.size() == 1);
      CHECK(r.events[0].level_ice == 0);
      CHECK(r.events[0].mode == FractureEvent::Mode::Bending);
    } else {
      CHECK(r.events.empty());
    }
  }
}
