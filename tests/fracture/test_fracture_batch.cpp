// The deferred fracture batch (Metrikin 2014 Sec. 5.5; fracture/fracture.hpp): load thresholds against
// PHYSICS.md, splitting and bending through computeFractures, area conservation, level ice, ids, determinism.
#include <catch2/catch.hpp>

#include "fracture/fracture.hpp"
#include "kernels/geometry/polygon.hpp"
#include "rectangular_sheet.hpp"
#include "fracture/detail/polygon_cleaning.hpp"
#include "fracture/plate_formulas.hpp"
#include "kernels/types/input_error.hpp"
#include "kernels/types/scenario.hpp"
#include "kernels/random.hpp"
#include "kernels/runtime.hpp"

#include <algorithm>
#include <cmath>

using namespace icetank;
using V = Eigen::Vector2d;

namespace {
constexpr double kH = 0.5, kSigmaF = 5e5, kPatchArea = 0.5;

World makeWorld() {
  World w;
  w.env.water_density_kgpm3 = 1025;
  w.env.gravity_mps2 = Eigen::Vector3d(0, 0, -9.81);
  w.ice_materials = {IceMaterial{900, 5e9, 0.3}};
  return w;
}
FloeSpec rectangle(double x0, double y0, double w, double h) {
  FloeSpec s;
  s.outline_world_m = {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}};
  s.thickness_m = kH;
  s.density_kgpm3 = 900;
  s.sigma_f_Pa = kSigmaF;
  s.flags = kFloeBreakable;
  s.center_z_m = -0.06;
  return s;
}
// A patch on the bottom edge (y = y_edge) of a floe: the hull pushes down and into +y.
CrushingPatch bottomPatch(std::int64_t floe, double x, double y_edge, double vertical_N) {
  CrushingPatch p;
  p.ice = floeHandle(floe);
  p.floe_index = floe;
  p.area_m2 = kPatchArea;
  p.load_point_m = Eigen::Vector3d(x, y_edge + 0.3, 0);
  p.normal = Eigen::Vector3d(0, -1, 1).normalized();   // from the ice into the vessel
  p.force_N = Eigen::Vector3d(0, 0.5 * vertical_N, -vertical_N);
  return p;
}
PlateProperties plate() { return plateProperties(kH, 5e9, 0.3, 1025, 9.81); }
// PHYSICS.md §2: sigma_max = 6 (P / N) S(alpha) / ((pi / N) h^2) = sigma_f at P*.
double bendingLoad_N() {
  const double alpha = loadRadius_m(kPatchArea) / characteristicLength_m(plate());
  return kSigmaF * M_PI * kH * kH / (6.0 * wedgeStressFactor(alpha));
}
double area(const Polygon2& p) { return std::abs(signedArea(p)); }
double childrenArea(const FractureResult& r, std::size_t e) {
  double a = 0;
  for (std::int32_t k = 0; k < r.records[e].child_count; ++k)
    a += area(r.batch.append[static_cast<std::size_t>(r.records[e].first_child + k)].outline_world_m);
  return a;
}
FractureSettings settings() { return fractureSettingsFrom(IceProperties{}); }
}  // namespace

TEST_CASE("a floe pushed down at its edge breaks in bending at the load where sigma_max = sigma_f",
          "[fracture][batch]") {
  const double p_star = bendingLoad_N();
  // Radial cracking comes first (PHYSICS.md §1), so bending decides the load.
  REQUIRE(edgeStress_Pa(plate(), 0.99 * p_star, loadRadius_m(kPatchArea)) > kSigmaF);
  World w = makeWorld();
  w.floes.append({rectangle(0, 0, 60, 60)});   // 60 m > S_k R_bending: no splitting
  CrushingPatches patches;
  patches.patches = {bottomPatch(0, 30, 0, 0.99 * p_star)};
  // A large horizontal load changes nothing: only f_z breaks the floe.
  patches.patches[0].force_N.y() = 10 * p_star;
  CHECK(computeFractures(w, patches, settings(), 0.0, 7, 1).empty());
  for (double factor : {1.01, 1.5}) {
    patches.patches[0].force_N.z() = -factor * p_star;
    const FractureResult r = computeFractures(w, patches, settings(), 0.0, 7, 1);
    REQUIRE(r.events.size() == 1);
    CHECK(r.events[0].mode == FractureEvent::Mode::Bending);
    CHECK(r.records[0].wedge_stress_Pa == Approx(factor * kSigmaF).epsilon(1e-12));
    CHECK(r.records[0].bending_radius_m == Approx(bendingRadius_m(plate(), loadRadius_m(kPatchArea))).epsilon(1e-14));
    // N wedges and the remnant, and the area is conserved: children + flakes/cleaning == parent.
    CHECK(r.records[0].child_count == r.records[0].n_wedges + 1);
    CHECK(childrenArea(r, 0) + r.records[0].discarded_area_m2 == Approx(3600.0).epsilon(1e-9));
    CHECK(r.batch.remove_indices == std::vector<std::int64_t>{0});
  }
}

TEST_CASE("a floe a little longer than R_bending splits along the shortest ray", "[fracture][batch]") {
  const double r_b = bendingRadius_m(plate(), loadRadius_m(kPatchArea));
  const double H = 1.5 * r_b, W = 2 * H;   // R_bending < crack < 2 R_bending, halves near square
  World w = makeWorld();
  w.floes.append({rectangle(0, 0, W, H)});
  CrushingPatches patches;
  patches.patches = {bottomPatch(0, W / 2, 0, 3 * bendingLoad_N())};
  FractureResult r = computeFractures(w, patches, settings(), 0.0, 11, 5);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].mode == FractureEvent::Mode::Splitting);
  REQUIRE(r.records[0].child_count == 2);
  // The crack leaves the start (inset 0.1 mm below the edge) at 90/N degrees off n_break for odd N, 0 for even.
  const int n = r.records[0].n_wedges;
  const double tilt = n % 2 ? M_PI / (2 * n) : 0.0, eps = 1e-4;
  const double x0 = W / 2 + eps * std::tan(tilt), x1 = W / 2 + (H + eps) * std::tan(tilt);
  const double left = H * 0.5 * (x0 + x1), right = W * H - left;
  std::vector<double> got = {area(r.batch.append[0].outline_world_m), area(r.batch.append[1].outline_world_m)};
  std::sort(got.begin(), got.end());
  CHECK(got[0] == Approx(std::min(left, right)).epsilon(1e-9));
  CHECK(got[1] == Approx(std::max(left, right)).epsilon(1e-9));
  // Children get consecutive ids from nextId(), the parent's id, generation 1, and replace the parent.
  const FloeId first = w.floes.nextId(), parent = w.floes.id(0);
  applyFractures(w, r);
  CHECK(r.events[0].children_ids == std::vector<std::uint64_t>{first, first + 1});
  REQUIRE(w.floes.size() == 2);
  for (std::int64_t i = 0; i < 2; ++i) {
    CHECK(w.floes.id(i) == first + static_cast<FloeId>(i));
    CHECK(w.floes.parent_id(i) == parent);
    CHECK(w.floes.generation(i) == 1);
    CHECK(w.floes.area_m2(i) == Approx(area(r.batch.append[static_cast<std::size_t>(i)].outline_world_m)).epsilon(1e-12));
  }
  CHECK(w.floes.area_m2(0) + w.floes.area_m2(1) == Approx(W * H).epsilon(1e-12));
}

TEST_CASE("the level ice sheet stays and loses exactly the area of the pieces it gives", "[fracture][batch]") {
  World w = makeWorld();
  const LevelIce sheet = test::rectangularSheet(kH, kSigmaF);
  w.level_ice.push_back(sheet);
  CrushingPatch p;
  p.ice = rigidHandle(0);
  p.level_ice = 0;
  p.area_m2 = kPatchArea;
  p.load_point_m = Eigen::Vector3d(0.3, 0, 0);
  p.normal = Eigen::Vector3d(-1, 0, 1).normalized();
  p.force_N = Eigen::Vector3d(-bendingLoad_N(), 0, -3 * bendingLoad_N());
  CrushingPatches patches;
  patches.patches = {p};
  FractureResult r = computeFractures(w, patches, settings(), 0.01, 3, 2);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].mode == FractureEvent::Mode::Bending);
  CHECK(r.events[0].level_ice == 0);
  CHECK(r.events[0].parent_id == kNoParent);
  CHECK(r.batch.remove_indices.empty());
  CHECK(r.records[0].child_count == r.records[0].n_wedges);
  const double loss = 12000.0 - r.records[0].remaining_area_m2;
  CHECK(childrenArea(r, 0) + r.records[0].discarded_area_m2 == Approx(loss).epsilon(1e-9));
  for (const FloeSpec& s : r.batch.append) {
    CHECK((s.flags & kFloeFromLevelIce) != 0);
    CHECK(s.velocity_mps.norm() == 0.0);
    CHECK(s.center_z_m == Approx(sheet.top_z_m - kH / 2).epsilon(1e-15));
  }
  applyFractures(w, r);
  CHECK(w.floes.size() == r.records[0].child_count);
  const LevelIce& after = w.level_ice[0];
  CHECK(area(after.outline_m) == Approx(r.records[0].remaining_area_m2).epsilon(1e-14));
  double pieces = 0;
  for (const Polygon2& c : after.convex_pieces_m) {
    CHECK(isConvex(c));
    pieces += area(c);
  }
  CHECK(pieces == Approx(area(after.outline_m)).epsilon(1e-12));
  CHECK(after.convex_pieces_m.size() > 1);   // the bitten edge made the sheet concave

  // The concave sheet breaks again next to the first bite and keeps the book-keeping exact.
  const double area_before = area(after.outline_m);
  patches.patches[0].load_point_m = Eigen::Vector3d(0.3, 6.0, 0);
  FractureResult r2 = computeFractures(w, patches, settings(), 0.01, 3, 3);
  REQUIRE(r2.events.size() == 1);
  CHECK(r2.records[0].parent_area_m2 == Approx(area_before).epsilon(1e-14));
  const double loss2 = area_before - r2.records[0].remaining_area_m2;
  CHECK(loss2 > 0);
  CHECK(childrenArea(r2, 0) + r2.records[0].discarded_area_m2 == Approx(loss2).epsilon(1e-9));
  applyFractures(w, r2);
  CHECK(w.floes.size() == r.records[0].child_count + r2.records[0].child_count);
}

TEST_CASE("a floe breaks once per step, from its first breaking patch", "[fracture][batch]") {
  World w = makeWorld();
  w.floes.append({rectangle(0, 0, 60, 60), rectangle(100, 0, 60, 60)});
  w.floes.flags(1) = 0;   // not breakable: its patch is ignored
  CrushingPatches patches;
  patches.patches = {bottomPatch(0, 20, 0, 2 * bendingLoad_N()), bottomPatch(0, 40, 0, 2 * bendingLoad_N()),
                     bottomPatch(1, 130, 0, 2 * bendingLoad_N())};
  const FractureResult r = computeFractures(w, patches, settings(), 0.0, 1, 1);
  REQUIRE(r.events.size() == 1);
  CHECK(r.records[0].patch == 0);
  CHECK(r.events[0].parent_id == w.floes.id(0));
  FractureSettings off = settings();
  off.enabled = false;
  CHECK(computeFractures(w, patches, off, 0.0, 1, 1).empty());
}

TEST_CASE("the same patches give the same batch and events at 1 and 2 threads", "[fracture][batch]") {
  World w = makeWorld();
  std::vector<FloeSpec> specs;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 5; ++j) specs.push_back(rectangle(20.0 * i, 20.0 * j, 12.0 - 0.5 * j, 9.0 + 0.7 * i));
  w.floes.append(specs);
  CrushingPatches patches;
  const double p_star = bendingLoad_N();
  for (std::int64_t f = 0; f < w.floes.size(); ++f) {
    CounterRng rng(99, RandomStream::IceField, 0, static_cast<std::uint64_t>(f));
    const int count = f % 3 == 0 ? 2 : 1;
    for (int k = 0; k < count; ++k) {
      const double x0 = specs[static_cast<std::size_t>(f)].outline_world_m[0].x();
      const double y0 = specs[static_cast<std::size_t>(f)].outline_world_m[0].y();
      const double wdt = specs[static_cast<std::size_t>(f)].outline_world_m[1].x() - x0;
      CrushingPatch p = bottomPatch(f, x0 + rng.uniform(0.5, wdt - 0.5), y0, rng.uniform(0.3, 4.0) * p_star);
      p.normal = Eigen::Vector3d(rng.uniform(-0.5, 0.5), -1, 1).normalized();
      patches.patches.push_back(p);
    }
  }
  Runtime* rt = Runtime::instance();
  REQUIRE(rt != nullptr);
  const int saved = rt->threads();
  rt->setThreads(1);
  FractureResult a = computeFractures(w, patches, settings(), 0.01, 5, 17);
  rt->setThreads(2);
  FractureResult b = computeFractures(w, patches, settings(), 0.01, 5, 17);
  rt->setThreads(saved);
  REQUIRE(a.events.size() == b.events.size());
  CHECK(a.events.size() > 10);
  CHECK(a.batch.remove_indices == b.batch.remove_indices);
  REQUIRE(a.batch.append.size() == b.batch.append.size());
  bool same = true;
  for (std::size_t i = 0; i < a.batch.append.size(); ++i) {
    same = same && a.batch.append[i].outline_world_m == b.batch.append[i].outline_world_m &&
           a.batch.append[i].velocity_mps == b.batch.append[i].velocity_mps &&
           a.batch.append[i].convex_pieces_world_m == b.batch.append[i].convex_pieces_world_m;
  }
  CHECK(same);
  int splits = 0, bends = 0;
  for (std::size_t e = 0; e < a.events.size(); ++e) {
    CHECK(a.events[e].parent_id == b.events[e].parent_id);
    CHECK(a.events[e].mode == b.events[e].mode);
    CHECK(a.records[e].n_wedges == b.records[e].n_wedges);
    splits += a.events[e].mode == FractureEvent::Mode::Splitting;
    bends += a.events[e].mode == FractureEvent::Mode::Bending;
    // Events are in stable-id order and conserve area.
    if (e > 0) CHECK(a.events[e].parent_id > a.events[e - 1].parent_id);
    CHECK(childrenArea(a, e) + a.records[e].discarded_area_m2 == Approx(a.records[e].parent_area_m2).epsilon(1e-9));
  }
  CHECK(splits > 0);
  CHECK(bends > 0);
  // No piece below the flake limit survives, and every concave child has convex pieces summing to it.
  for (const FloeSpec& s : a.batch.append) {
    CHECK(area(s.outline_world_m) >= settings().thresholds.flake_area_m2);
    if (!isConvex(s.outline_world_m)) {
      double sum = 0;
      for (const Polygon2& c : s.convex_pieces_world_m) sum += area(c);
      CHECK(sum == Approx(area(s.outline_world_m)).epsilon(1e-9));
    }
  }
  // Applying keeps the floe count: survivors + children.
  const std::int64_t before = w.floes.size();
  applyFractures(w, a);
  CHECK(w.floes.size() == before - static_cast<std::int64_t>(a.batch.remove_indices.size()) +
                              static_cast<std::int64_t>(a.batch.append.size()));
}

TEST_CASE("fracture settings come from the ice properties and bad values name the element", "[fracture][batch]") {
  IceProperties ice;
  ice.geometric_scale = 10;
  ice.split_length_factor = 3;
  const FractureSettings s = fractureSettingsFrom(ice);
  CHECK(s.thresholds.flake_area_m2 == Approx(2e-2).epsilon(1e-14));
  CHECK(s.split_length_factor == 3);
  ice.split_length_factor = 0.5;
  CHECK_THROWS_AS(fractureSettingsFrom(ice), InputError);
  try {
    fractureSettingsFrom(ice);
  } catch (const InputError& e) {
    CHECK(e.element() == "/scenario/scene/ice/split_length_factor");
  }
  ice.split_length_factor = 2;
  ice.geometric_scale = 0;
  CHECK_THROWS_AS(fractureSettingsFrom(ice), InputError);
  ice.geometric_scale = 1;
  ice.narrowness_ratio = std::nan("");
  CHECK_THROWS_AS(fractureSettingsFrom(ice), InputError);
}
