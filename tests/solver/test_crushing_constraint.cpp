// The ice crushing constraint (Metrikin 2014, Sec. 5.2): patch geometry against exact overlaps of polyhedral
// hulls with floes, the p_lim formula of Sec. 5.2.2 by hand, contact association, validity rules, f_ice, and
// bit-identical results at 1 and 2 threads.
#include "solver/crushing_constraint.hpp"

#include "kernels/random.hpp"
#include "kernels/runtime.hpp"
#include "tests/solver/test_crushing_meshes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace icetank;
using icetank::kPi;

namespace {

constexpr double kDt = 0.01, kSigmaC = 2e6, kH = 0.5;
constexpr std::uint64_t kSeed = 42;
constexpr std::int64_t kStep = 7;

World vesselWorld(TriangleMesh hull) {
  World w;
  RigidBody v;
  v.name = "vessel";
  v.role = BodyRole::Vessel;
  v.motion = MotionType::Dynamic;
  v.fluid_mesh = std::make_shared<const TriangleMesh>(std::move(hull));
  w.bodies.push_back(v);
  w.vessel = 0;
  return w;
}

FloeSpec squareFloe(double x0, double x1, double y0, double y1, bool breakable = true, double h = kH) {
  FloeSpec s;
  s.outline_world_m = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  s.thickness_m = h;
  s.sigma_c_Pa = kSigmaC;
  s.flags = breakable ? kFloeBreakable : 0u;
  s.center_z_m = 0.0;   // top face at z = h/2
  return s;
}

// Appends a contact between a and b with witness points at `at` (both) and normal n (a -> b).
std::int64_t addContact(ContactBuffers& c, BodyHandle a, BodyHandle b, const Eigen::Vector3d& at,
                        const Eigen::Vector3d& n, ContactPair kind = ContactPair::IceStructure) {
  const std::int64_t i = c.size();
  c.resize(i + 1);
  c.body_a(i) = a;
  c.body_b(i) = b;
  store3(c.point_a_m, i, at);
  store3(c.point_b_m, i, at);
  store3(c.normal, i, n);
  const Eigen::Vector3d t1 = n.unitOrthogonal();
  store3(c.tangent1, i, t1);
  store3(c.tangent2, i, n.cross(t1));
  c.depth_m(i) = 0.01;
  c.impulse_limit_Ns(i) = kUnlimitedImpulse;
  c.patch_id(i) = -1;
  c.pair_kind(i) = static_cast<std::uint8_t>(kind);
  c.position_correction(i) = 1;
  c.impulse_normal_Ns(i) = c.impulse_tangent1_Ns(i) = c.impulse_tangent2_Ns(i) = 0;
  return i;
}

double gammaOf(const World& w, std::int64_t floe) {
  CounterRng rng(kSeed, RandomStream::CrushingGamma, kStep, w.floes.id(floe));
  return rng.uniform(0.5, 1.0);
}

const BodyHandle kVessel = rigidHandle(0);

}  // namespace

TEST_CASE("the paper's p_lim is dt gamma sigma_c A / max(0.05, n_z N), as computed by hand", "[solver][crushing]") {
  CHECK(paperCrushingImpulseLimit_Ns(0.01, 0.75, 2e6, 3.2, 0.5, 4) == Approx(0.01 * 0.75 * 2e6 * 3.2 / 2.0).epsilon(1e-15));
  CHECK(paperCrushingImpulseLimit_Ns(0.01, 0.75, 2e6, 3.2, 0.0, 4) == Approx(0.01 * 0.75 * 2e6 * 3.2 / 0.05).epsilon(1e-15));
  CHECK(paperCrushingImpulseLimit_Ns(0.02, 1.0, 1e6, 1.0, 0.01, 3) == Approx(0.02 * 1e6 / 0.05).epsilon(1e-15));
  CHECK(contactCrushingImpulseLimit_Ns(0.01, 0.75, 2e6, 1.2, 4) == Approx(0.01 * 0.75 * 2e6 * 1.2 / 4).epsilon(1e-15));
  CHECK(contactCrushingImpulseLimit_Ns(0.01, 0.75, 2e6, 1.2, 0) == Approx(0.01 * 0.75 * 2e6 * 1.2).epsilon(1e-15));
}

namespace {
// Brute-force oracle of the contact area: a plane face of width w through ice of thickness h, in the vertical
// section across the waterline (s horizontal, positive into the ice, whose edge is s = 0; z up, top face
// z = 0). The face leaves the top plane at s = d (plan-view penetration) and runs down and back along
// (-n_z, -n_h) (it overhangs: Sec. 5.2.1 keeps only n_z >= 0). Midpoint rule over the face's length of the
// indicator "inside the ice slab", times w.
double faceAreaInIce_m2(double d_m, double n_z, double w_m, double h_m) {
  const double n_h = std::sqrt(1 - n_z * n_z);
  const double length_m = 4 * (d_m + h_m);   // longer than any part of the face inside the slab
  const int samples = 400000;
  double inside_m = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = (k + 0.5) * length_m / samples;
    const double s = d_m - n_z * t, z = -n_h * t;
    if (s >= 0 && z >= -h_m) inside_m += length_m / samples;
  }
  return w_m * inside_m;
}
}  // namespace

TEST_CASE("the contact area is the face area inside the ice: A / n_z while shallow, w h / n_h once through",
          "[solver][crushing]") {
  const double w = 3.0, h = 0.5;
  // Sloping faces at 20..70 deg from the vertical, penetrations on both sides of the transition d = h n_z / n_h.
  for (double beta_deg : {20.0, 35.0, 50.0, 70.0}) {
    const double n_z = std::sin(beta_deg * kPi / 180), n_h = std::cos(beta_deg * kPi / 180);
    for (double d : {0.02, 0.1, 0.3, 0.8, 2.0}) {
      const double A = w * d;
      const double oracle = faceAreaInIce_m2(d, n_z, w, h);
      CHECK(crushingContactArea_m2(A, n_z, w, h) == Approx(oracle).epsilon(1e-4));
      CHECK(crushingContactArea_m2(A, n_z, w, h) == Approx(std::min(A / n_z, w * h / n_h)).epsilon(1e-14));
    }
  }
  // Vertical wall: the full-thickness strip from the first touch, whatever the penetration (the paper's
  // cut-off case); rounding below zero counts as vertical.
  for (double d : {1e-4, 0.1, 0.4})
    CHECK(crushingContactArea_m2(w * d, 0.0, w, h) == Approx(faceAreaInIce_m2(d, 0.0, w, h)).epsilon(1e-4));
  CHECK(crushingContactArea_m2(0.3, 0.0, w, h) == w * h);
  CHECK(crushingContactArea_m2(0.3, -1e-10, w, h) == w * h);
  // A flat bottom on the ice (n_z = 1): the plan-view overlap itself.
  CHECK(crushingContactArea_m2(0.3, 1.0, 0.0, h) == 0.3);
}

TEST_CASE("a floe overlapping a box bow gets one patch of the analytic overlap, normal -x, and limited contacts",
          "[solver][crushing]") {
  World w = vesselWorld(makeBoxMesh(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(10, 3, 2)));
  w.floes.append({squareFloe(9.2, 13.2, -2, 2)});   // 0.8 m into the bow face x = 10, 4 m wide
  ContactBuffers c;
  for (double y : {-1.5, 0.0, 1.5}) addContact(c, kVessel, floeHandle(0), {10.0, y, 0.1}, {1, 0, 0});
  CrushingConstraint crushing(w.bodies[0]);
  CrushingPatches out;
  crushing.apply(w, c, out, IceProperties{}, kDt, kSeed, kStep);
  REQUIRE(out.patches.size() == 1);
  const CrushingPatch& p = out.patches[0];
  CHECK(p.ice == floeHandle(0));
  CHECK(p.floe_index == 0);
  CHECK(p.area_m2 == Approx(0.8 * 4.0).epsilon(1e-9));
  CHECK(test::polygonArea(p.polygon_m) == Approx(3.2).epsilon(1e-9));
  CHECK((p.load_point_m - Eigen::Vector3d(9.6, 0, 0.25)).norm() < 1e-9);
  CHECK((p.normal - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);   // from the ice into the vessel
  CHECK(p.contact_count == 3);
  CHECK(p.gamma == gammaOf(w, 0));
  // Vertical wall, contact model: sigma_c on the full-thickness strip w h = 4 x 0.5, shared by 3 contacts.
  CHECK(p.width_m == Approx(4.0).epsilon(1e-12));
  CHECK(p.contact_area_m2 == Approx(4.0 * kH).epsilon(1e-12));
  CHECK(p.impulse_limit_Ns == Approx(kDt * p.gamma * kSigmaC * 4.0 * kH / 3).epsilon(1e-12));
  for (std::int64_t i = 0; i < 3; ++i) {
    CHECK(c.impulse_limit_Ns(i) == p.impulse_limit_Ns);
    CHECK(c.patch_id(i) == 0);
    CHECK(c.position_correction(i) == 0);
  }
  SECTION("the paper's model leaves the wall 20 N d / h = 96 times stronger") {
    IceProperties paper;
    paper.crushing_area_model = CrushingAreaModel::Paper;
    CrushingPatches out_paper;
    crushing.apply(w, c, out_paper, paper, kDt, kSeed, kStep);
    REQUIRE(out_paper.patches.size() == 1);
    const CrushingPatch& q = out_paper.patches[0];
    CHECK(q.impulse_limit_Ns == Approx(kDt * q.gamma * kSigmaC * 3.2 / 0.05).epsilon(1e-12));
    CHECK(q.contact_area_m2 == Approx(3 * 3.2 / 0.05).epsilon(1e-12));   // N p_lim / (dt gamma sigma_c)
    CHECK(q.impulse_limit_Ns / p.impulse_limit_Ns == Approx(20.0 * 3 * 0.8 / kH).epsilon(1e-12));
    CHECK(c.impulse_limit_Ns(0) == q.impulse_limit_Ns);
  }
}

TEST_CASE("a floe against a sloping bow gets p_lim with n_z = sin(beta) of the facet", "[solver][crushing]") {
  // Square frustum (faces x = +-a(z), y = +-a(z)) widening upwards: its faces lean out by beta, so the patch
  // normal (ice -> hull) is (-cos beta, 0, sin beta).
  const double r_bot = 2.0, r_top = 6.0, z_bot = -3.0, z_top = 1.0;
  World w = vesselWorld(test::makeFrustumMesh(4, r_bot, r_top, z_bot, z_top, 0.25 * kPi));
  const double top = 0.5 * kH;
  const double a = (r_bot + (r_top - r_bot) * (top - z_bot) / (z_top - z_bot)) / std::sqrt(2.0);
  const double beta = std::atan((r_top - r_bot) / std::sqrt(2.0) / (z_top - z_bot));
  w.floes.append({squareFloe(a - 0.5, a + 2.5, -1.0, 2.0)});
  ContactBuffers c;
  addContact(c, floeHandle(0), kVessel, {a - 0.2, 0.0, 0.0}, {-1, 0, 0});   // the floe as body a this time
  addContact(c, kVessel, floeHandle(0), {a - 0.2, 1.0, 0.0}, {1, 0, 0});
  CrushingConstraint crushing(w.bodies[0]);
  CrushingPatches out;
  crushing.apply(w, c, out, IceProperties{}, kDt, kSeed, kStep);
  REQUIRE(out.patches.size() == 1);
  const CrushingPatch& p = out.patches[0];
  CHECK(p.area_m2 == Approx(0.5 * 3.0).epsilon(1e-9));
  CHECK((p.normal - Eigen::Vector3d(-std::cos(beta), 0, std::sin(beta))).norm() < 1e-12);
  // 0.5 m plan-view penetration > h n_z / n_h = 0.354 m: the face cuts through the thickness, the contact is
  // the slant strip w h / cos(beta) over the floe's 3 m width.
  CHECK(p.width_m == Approx(3.0).epsilon(1e-9));
  REQUIRE(0.5 > kH * std::tan(beta));
  CHECK(p.contact_area_m2 == Approx(3.0 * kH / std::cos(beta)).epsilon(1e-9));
  CHECK(p.impulse_limit_Ns == Approx(kDt * gammaOf(w, 0) * kSigmaC * 3.0 * kH / std::cos(beta) / 2).epsilon(1e-9));
  CHECK(c.impulse_limit_Ns(0) == p.impulse_limit_Ns);
  CHECK(c.impulse_limit_Ns(1) == p.impulse_limit_Ns);
  SECTION("a shallow penetration crushes A / n_z, where the paper's formula agrees") {
    World shallow = vesselWorld(test::makeFrustumMesh(4, r_bot, r_top, z_bot, z_top, 0.25 * kPi));
    shallow.floes.append({squareFloe(a - 0.2, a + 2.8, -1.0, 2.0)});   // 0.2 m < 0.354 m
    CrushingPatches o1, o2;
    crushing.apply(shallow, c, o1, IceProperties{}, kDt, kSeed, kStep);
    IceProperties paper;
    paper.crushing_area_model = CrushingAreaModel::Paper;
    ContactBuffers c2 = c;
    crushing.apply(shallow, c2, o2, paper, kDt, kSeed, kStep);
    REQUIRE(o1.patches.size() == 1);
    REQUIRE(o2.patches.size() == 1);
    CHECK(o1.patches[0].contact_area_m2 == Approx(0.2 * 3.0 / std::sin(beta)).epsilon(1e-9));
    CHECK(o1.patches[0].impulse_limit_Ns == Approx(o2.patches[0].impulse_limit_Ns).epsilon(1e-12));
  }
}

TEST_CASE("ice that only touches the hull gets the zero-penetration patch: w h at a wall, about 0 on a slope",
          "[solver][crushing]") {
  // The narrow phase keeps contacts down to -1e-10 m; an ice edge on the bow face (or a hair short of it)
  // overlaps the section with no area. The pieces are then grown by 5 nm: a sliver with the hull's normal.
  for (double gap : {0.0, 1e-12, 1e-10}) {
    World w = vesselWorld(makeBoxMesh(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(10, 3, 2)));
    w.floes.append({squareFloe(10.0 + gap, 14.0, -2, 2)});
    ContactBuffers c;
    for (double y : {-1.0, 1.0}) addContact(c, kVessel, floeHandle(0), {10.0, y, 0.1}, {1, 0, 0});
    CrushingConstraint crushing(w.bodies[0]);
    CrushingPatches out;
    crushing.apply(w, c, out, IceProperties{}, kDt, kSeed, kStep);
    INFO("gap " << gap << " m");
    REQUIRE(out.patches.size() == 1);
    const CrushingPatch& p = out.patches[0];
    CHECK(p.area_m2 < 4.0 * 1e-8);
    CHECK((p.normal - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);
    CHECK(p.width_m == Approx(4.0).epsilon(1e-8));
    CHECK(p.impulse_limit_Ns == Approx(kDt * p.gamma * kSigmaC * 4.0 * kH / 2).epsilon(1e-8));
    CHECK(c.patch_id(0) == 0);
    CHECK(c.patch_id(1) == 0);
  }
  SECTION("a contact whose top-face plane gives no overlap gets the limit-only edge patch") {
    // The floe is 1 mm off the hull at its top plane, but the contact exists (a tilted piece touching with an
    // edge below that plane): sigma_c over the edge square h x h, push-out kept, never fractured.
    World w = vesselWorld(makeBoxMesh(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(10, 3, 2)));
    w.floes.append({squareFloe(10.001, 14.0, -2, 2)});
    ContactBuffers c;
    addContact(c, kVessel, floeHandle(0), {10.0, 0, 0.1}, {1, 0, 0});
    CrushingConstraint crushing(w.bodies[0]);
    CrushingPatches out;
    crushing.apply(w, c, out, IceProperties{}, kDt, kSeed, kStep);
    REQUIRE(out.patches.size() == 1);
    const CrushingPatch& p = out.patches[0];
    CHECK_FALSE(p.may_fracture);
    CHECK((p.normal - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);   // from the ice into the vessel
    CHECK(p.contact_area_m2 == Approx(kH * kH).epsilon(1e-12));      // vertical face: the strip w h, w = h
    CHECK(c.impulse_limit_Ns(0) == Approx(kDt * p.gamma * kSigmaC * kH * kH).epsilon(1e-12));
    CHECK(c.patch_id(0) == 0);
    CHECK(c.position_correction(0) == 1);
  }
  SECTION("on a sloping face the touching contact is a line: its limit is about zero") {
    const double r_bot = 2.0, r_top = 6.0, z_bot = -3.0, z_top = 1.0;
    World cone = vesselWorld(test::makeFrustumMesh(4, r_bot, r_top, z_bot, z_top, 0.25 * kPi));
    const double a = (r_bot + (r_top - r_bot) * (0.5 * kH - z_bot) / (z_top - z_bot)) / std::sqrt(2.0);
    cone.floes.append({squareFloe(a, a + 3.0, -1.0, 2.0)});
    ContactBuffers c;
    addContact(c, kVessel, floeHandle(0), {a, 0.0, 0.0}, {1, 0, 0});
    CrushingConstraint crushing(cone.bodies[0]);
    CrushingPatches out;
    crushing.apply(cone, c, out, IceProperties{}, kDt, kSeed, kStep);
    REQUIRE(out.patches.size() == 1);
    CHECK(out.patches[0].normal.z() > 0.5);
    CHECK(out.patches[0].contact_area_m2 < 1e-7);   // 3 m x ~5 nm / sin(beta)
    CHECK(c.impulse_limit_Ns(0) < 1e-7 * kDt * kSigmaC);
  }
}

TEST_CASE("a patch whose normal points from the hull into the ice is discarded; its contacts get the edge patch",
          "[solver][crushing]") {
  // Frustum narrowing upwards: the hull overhangs the ice, n_polygon,z < 0 (Sec. 5.2.1 validity rule).
  World w = vesselWorld(test::makeFrustumMesh(4, 6.0, 2.0, -3.0, 1.0, 0.25 * kPi));
  const double a = (6.0 + (2.0 - 6.0) * (0.25 + 3.0) / 4.0) / std::sqrt(2.0);
  w.floes.append({squareFloe(a - 0.5, a + 2.5, -1.0, 2.0)});
  ContactBuffers c;
  addContact(c, kVessel, floeHandle(0), {a, 0.0, 0.0}, {1, 0, 0});
  c.impulse_limit_Ns(0) = 5.0;   // stale value from elsewhere is reset
  CrushingConstraint crushing(w.bodies[0]);
  CrushingPatches out;
  crushing.apply(w, c, out, IceProperties{}, kDt, kSeed, kStep);
  // The section's patch is invalid (Sec. 5.2.1), so the only patch is the edge patch along the contact
  // normal (x, from the vessel to the ice: the patch normal is -x), limit only.
  REQUIRE(out.patches.size() == 1);
  CHECK_FALSE(out.patches[0].may_fracture);
  CHECK((out.patches[0].normal - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);
  CHECK(c.impulse_limit_Ns(0) == Approx(kDt * out.patches[0].gamma * kSigmaC * kH * kH).epsilon(1e-12));
  CHECK(c.patch_id(0) == 0);
  CHECK(c.position_correction(0) == 1);
}

TEST_CASE("unbreakable and small floes get a limit-only patch, ice-ice contacts are left alone",
          "[solver][crushing]") {
  // Ice transmits at most sigma_c over the contact area whatever its size (docs/crushing.md): every floe at
  // the hull gets its patch and limit. A floe below the breakable size or not flagged breakable keeps its
  // split-impulse push-out and its patch never fractures (may_fracture false).
  World w = vesselWorld(makeBoxMesh(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(10, 3, 2)));
  w.floes.append({squareFloe(9.5, 12.5, -1, 2, false),          // not flagged breakable
                  squareFloe(9.5, 11.0, -1, 0.5, true),         // 2.25 m^2 < 20 h^2 = 5 m^2
                  squareFloe(9.5, 12.5, -1, 2, true)});         // breakable
  ContactBuffers c;
  addContact(c, kVessel, floeHandle(0), {10, 0, 0}, {1, 0, 0});
  addContact(c, kVessel, floeHandle(1), {10, 0, 0}, {1, 0, 0});
  addContact(c, floeHandle(2), floeHandle(0), {11, 0, 0}, {0, 1, 0}, ContactPair::IceIce);
  addContact(c, kVessel, floeHandle(2), {10, 0, 0}, {1, 0, 0});
  CrushingConstraint crushing(w.bodies[0]);
  CrushingPatches out;
  crushing.apply(w, c, out, IceProperties{}, kDt, kSeed, kStep);
  REQUIRE(out.patches.size() == 3);   // in ice-handle order: floes 0, 1, 2
  for (std::int64_t f = 0; f < 3; ++f) CHECK(out.patches[static_cast<std::size_t>(f)].floe_index == f);
  CHECK_FALSE(out.patches[0].may_fracture);
  CHECK_FALSE(out.patches[1].may_fracture);
  CHECK(out.patches[2].may_fracture);
  CHECK(out.patches[2].area_m2 == Approx(0.5 * 3.0).epsilon(1e-9));
  // Hull contacts: each on its floe's patch, with that patch's finite limit.
  const std::int64_t hull_contact[3] = {0, 1, 3};
  for (int f = 0; f < 3; ++f) {
    const std::int64_t i = hull_contact[f];
    CHECK(c.patch_id(i) == f);
    CHECK(c.impulse_limit_Ns(i) == out.patches[static_cast<std::size_t>(f)].impulse_limit_Ns);
    CHECK(std::isfinite(c.impulse_limit_Ns(i)));
  }
  CHECK(c.position_correction(0) == 1);   // limit only: still pushed out of the hull
  CHECK(c.position_correction(1) == 1);
  CHECK(c.position_correction(3) == 0);   // breakable ice against the vessel (Sec. 5.6)
  // The ice-ice contact is not the crushing constraint's.
  CHECK(c.impulse_limit_Ns(2) == kUnlimitedImpulse);
  CHECK(c.patch_id(2) == -1);
  CHECK(c.position_correction(2) == 1);
  SECTION("with fracture off the size criterion alone decides which patches are more than a limit") {
    // The field generators flag no floe kFloeBreakable when <breakable> is false; floe 0 is above
    // L_breakable h^2 and crushes as breakable ice would, the small floe 1 is limit only.
    IceProperties no_fracture;
    no_fracture.breakable = false;
    CrushingPatches o;
    crushing.apply(w, c, o, no_fracture, kDt, kSeed, kStep);
    REQUIRE(o.patches.size() == 3);
    CHECK(o.patches[0].may_fracture);
    CHECK_FALSE(o.patches[1].may_fracture);
    CHECK(c.position_correction(0) == 0);
    CHECK(c.position_correction(1) == 1);
  }
}

TEST_CASE("contacts go to the patch with the nearest load point, each patch counting its own", "[solver][crushing]") {
  // Two hulls (a catamaran's demi-hulls) under one floe: two loops, two patches with their own areas.
  World w = vesselWorld(test::mergeMeshes({makeBoxMesh(Eigen::Vector3d(0, 4, -1), Eigen::Vector3d(10, 1, 2)),
                                           makeBoxMesh(Eigen::Vector3d(0, -4, -1), Eigen::Vector3d(10, 1, 2))}));
  w.floes.append({squareFloe(9.0, 14.0, -4.5, 4.5)});   // 1 m over each bow: two 1 x 1.5 overlaps
  ContactBuffers c;
  addContact(c, kVessel, floeHandle(0), {10, 4.2, 0}, {1, 0, 0});
  addContact(c, kVessel, floeHandle(0), {10, -4.0, 0}, {1, 0, 0});
  addContact(c, kVessel, floeHandle(0), {10, 3.5, 0}, {1, 0, 0});
  CrushingConstraint crushing(w.bodies[0]);
  CrushingPatches out;
  crushing.apply(w, c, out, IceProperties{}, kDt, kSeed, kStep);
  REQUIRE(out.patches.size() == 2);
  const int north = out.patches[0].load_point_m.y() > 0 ? 0 : 1;
  CHECK(out.patches[north].area_m2 == Approx(1.0 * 1.5).epsilon(1e-9));
  CHECK(out.patches[1 - north].area_m2 == Approx(1.0 * 1.5).epsilon(1e-9));
  CHECK(out.patches[north].contact_count == 2);
  CHECK(out.patches[1 - north].contact_count == 1);
  CHECK(c.patch_id(0) == north);
  CHECK(c.patch_id(2) == north);
  CHECK(c.patch_id(1) == 1 - north);
  // Two patches of one floe draw successive gammas of the floe's stream.
  CounterRng rng(kSeed, RandomStream::CrushingGamma, kStep, w.floes.id(0));
  CHECK(out.patches[0].gamma == rng.uniform(0.5, 1.0));
  CHECK(out.patches[1].gamma == rng.uniform(0.5, 1.0));
  // Each patch is a 1 m x 1.5 m corner of floe around a demi-hull's bow, its edges on the bow face (1.5 m) and
  // the inner side face (1 m): the length-weighted normal leans by atan(1 / 1.5) and the width is the
  // rectangle's extent across it, (1.5 * 1.5 + 1 * 1) / sqrt(1.5^2 + 1) = sqrt(3.25) m. Vertical faces: the
  // contact model limits each to sigma_c w h.
  const double w_corner = std::sqrt(3.25);
  CHECK(out.patches[1 - north].width_m == Approx(w_corner).epsilon(1e-9));
  CHECK(c.impulse_limit_Ns(1) == Approx(kDt * out.patches[1 - north].gamma * kSigmaC * w_corner * kH).epsilon(1e-9));
  CHECK(c.impulse_limit_Ns(0) == Approx(kDt * out.patches[north].gamma * kSigmaC * w_corner * kH / 2).epsilon(1e-9));
}

TEST_CASE("a concave floe and the level ice clip against their convex pieces: the overlap area is exact",
          "[solver][crushing]") {
  World w = vesselWorld(makeBoxMesh(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(10, 3, 2)));
  // L-shaped floe around the bow corner (x = 10, y = 3): pieces [8,12]x[1,2] and [8,9]x[2,5].
  FloeSpec L;
  L.outline_world_m = {{8, 1}, {12, 1}, {12, 2}, {9, 2}, {9, 5}, {8, 5}};
  L.convex_pieces_world_m = {{{8, 1}, {12, 1}, {12, 2}, {8, 2}}, {{8, 2}, {9, 2}, {9, 5}, {8, 5}}};
  L.thickness_m = 0.3;
  L.sigma_c_Pa = kSigmaC;
  L.flags = kFloeBreakable;
  w.floes.append({L});
  // Level ice ahead of the bow with a notch: outline x in [9.5, 40], y in [-20, 20] minus [9.5, 11] x [-1, 1].
  RigidBody sheet;
  sheet.name = "level ice";
  sheet.role = BodyRole::LevelIce;
  w.bodies.push_back(sheet);
  LevelIce li;
  li.body = 1;
  li.outline_m = {{9.5, -20}, {40, -20}, {40, 20}, {9.5, 20}, {9.5, 1}, {11, 1}, {11, -1}, {9.5, -1}};
  li.convex_pieces_m = {{{9.5, -20}, {40, -20}, {40, -1}, {9.5, -1}}, {{11, -1}, {40, -1}, {40, 1}, {11, 1}},
                        {{9.5, 1}, {40, 1}, {40, 20}, {9.5, 20}}};
  li.top_z_m = 0.1;
  li.sigma_c_Pa = 3e6;
  w.level_ice.push_back(li);
  ContactBuffers c;
  addContact(c, kVessel, floeHandle(0), {9.0, 2.0, 0.0}, {0, 1, 0});
  addContact(c, kVessel, rigidHandle(1), {10.0, 2.0, 0.1}, {1, 0, 0});
  CrushingConstraint crushing(w.bodies[0]);
  CrushingPatches out;
  crushing.apply(w, c, out, IceProperties{}, kDt, kSeed, kStep);
  // Floe: [8,10]x[1,2] + [8,9]x[2,3] = 2 + 1, one patch (the two parts touch along y = 2). Level ice: two
  // separate patches [9.5,10]x[1,3] and [9.5,10]x[-3,-1] on both sides of the notch.
  REQUIRE(out.patches.size() == 3);
  CHECK(out.patches[0].ice == floeHandle(0));
  CHECK(out.patches[0].area_m2 == Approx(3.0).epsilon(1e-9));
  CHECK(test::polygonArea(out.patches[0].polygon_m) == Approx(2.0).epsilon(1e-9));   // its largest part
  // Normal: 1 m of bow face (+x, cut by a triangle diagonal at y = 1.725) and 1 m of side face (+y):
  // length-weighted, -(1, 1, 0)/sqrt 2 whatever the tessellation.
  CHECK((out.patches[0].normal - Eigen::Vector3d(-1, -1, 0).normalized()).norm() < 1e-12);
  for (int k = 1; k <= 2; ++k) {
    CHECK(out.patches[k].ice == rigidHandle(1));
    CHECK(out.patches[k].level_ice == 0);
    CHECK(out.patches[k].floe_index == -1);
    CHECK(out.patches[k].area_m2 == Approx(1.0).epsilon(1e-9));
    CHECK(out.patches[k].load_point_m.z() == Approx(0.1).epsilon(1e-15));
    CHECK(std::abs(out.patches[k].load_point_m.y()) == Approx(2.0).epsilon(1e-9));
  }
  const int north = out.patches[1].load_point_m.y() > 0 ? 1 : 2;
  CHECK(out.patches[north].contact_count == 1);
  CHECK(out.patches[3 - north].contact_count == 0);
  // Each level-ice patch is 0.5 m x 2 m with 2 m on the bow face and 0.5 m on a side face (|y| = 3): the
  // length-weighted normal is along (2, +-0.5) and the width across it sqrt(2^2 + 0.5^2) m; vertical faces, so
  // sigma_c acts on w h with the LevelIce default thickness 0.5 m.
  const double w_sheet = std::sqrt(4.25);
  CHECK(out.patches[north].width_m == Approx(w_sheet).epsilon(1e-9));
  CHECK(out.patches[north].impulse_limit_Ns == Approx(kDt * out.patches[north].gamma * 3e6 * w_sheet * 0.5).epsilon(1e-9));
  CHECK(c.patch_id(1) == north);
  CHECK(c.impulse_limit_Ns(1) == out.patches[north].impulse_limit_Ns);
  CHECK(c.position_correction(1) == 0);
}

TEST_CASE("f_ice is the sum of the patch's contact impulses on the ice over dt", "[solver][crushing]") {
  ContactBuffers c;
  addContact(c, kVessel, floeHandle(3), {0, 0, 0}, {1, 0, 0});     // ice is b: gets +J
  addContact(c, floeHandle(3), kVessel, {0, 0, 0}, {0, 0, 1});     // ice is a: gets -J
  addContact(c, kVessel, floeHandle(5), {0, 0, 0}, {0, 1, 0});     // no patch
  c.patch_id(0) = 0;
  c.patch_id(1) = 0;
  c.impulse_normal_Ns(0) = 2.0;
  c.impulse_tangent1_Ns(0) = 0.5;
  c.impulse_normal_Ns(1) = 3.0;
  c.impulse_normal_Ns(2) = 100.0;
  CrushingPatches patches;
  patches.patches.resize(1);
  patches.patches[0].ice = floeHandle(3);
  accumulatePatchForces(c, 0.1, patches);
  const Eigen::Vector3d J0 = Eigen::Vector3d(2, 0, 0) + 0.5 * load3(c.tangent1, 0);
  const Eigen::Vector3d expected = (J0 - Eigen::Vector3d(0, 0, 3)) / 0.1;
  CHECK((patches.patches[0].force_N - expected).norm() < 1e-12);
}

TEST_CASE("crushing gives the same bits at 1 and 2 threads", "[solver][crushing]") {
  const test::WigleyGrid g{30.0, 4.0, 2.0, -1.8, 1.0, 80, 14};
  World w = vesselWorld(test::makeWigleyMesh(g));
  std::vector<FloeSpec> specs;
  const double h = 0.2;
  for (int k = 0; k < 320; ++k) {   // floes straddling the waterline on both sides, some rotated
    const double x = -14.0 + 28.0 * (k / 2) / 160.0;
    const double y = (k % 2 ? 1 : -1) * 0.5 * g.B * (1 - 4 * x * x / (g.L * g.L));
    const double c = std::cos(0.3 * k), s = std::sin(0.3 * k);
    FloeSpec f;
    for (const auto& v : std::vector<Eigen::Vector2d>{{-0.7, -0.6}, {0.7, -0.6}, {0.8, 0.6}, {-0.6, 0.7}})
      f.outline_world_m.emplace_back(x + c * v.x() - s * v.y(), y + s * v.x() + c * v.y());
    f.thickness_m = h;
    f.flags = kFloeBreakable;
    f.center_z_m = -0.3 + 0.02 * std::sin(k);   // below z = 0, where the Wigley sides flare out (valid patches)
    specs.push_back(f);
  }
  w.floes.append(specs);
  ContactBuffers base;
  for (int k = 0; k < 320; ++k)
    for (int m = 0; m < 1 + k % 3; ++m) {
      const Eigen::Vector3d p = load3(w.floes.position_m, k) + Eigen::Vector3d(0.1 * m, -0.05 * m, 0);
      addContact(base, kVessel, floeHandle(k), p, {0, k % 2 ? 1.0 : -1.0, 0});
    }
  CrushingConstraint crushing(w.bodies[0]);
  auto run = [&](int threads, ContactBuffers& c, CrushingPatches& out) {
    Runtime::instance()->setThreads(threads);
    c = ContactBuffers{};
    for (std::int64_t i = 0; i < base.size(); ++i)
      addContact(c, base.body_a(i), base.body_b(i), load3(base.point_a_m, i), load3(base.normal, i));
    crushing.apply(w, c, out, IceProperties{}, kDt, kSeed, kStep);
  };
  const int original = Runtime::instance()->threads();
  ContactBuffers c1, c2;
  CrushingPatches p1, p2;
  run(1, c1, p1);
  run(2, c2, p2);
  Runtime::instance()->setThreads(original);
  REQUIRE(p1.patches.size() > 200);
  REQUIRE(p1.patches.size() == p2.patches.size());
  for (std::size_t i = 0; i < p1.patches.size(); ++i) {
    CHECK(p1.patches[i].area_m2 == p2.patches[i].area_m2);
    CHECK(p1.patches[i].normal == p2.patches[i].normal);
    CHECK(p1.patches[i].load_point_m == p2.patches[i].load_point_m);
    CHECK(p1.patches[i].impulse_limit_Ns == p2.patches[i].impulse_limit_Ns);
    CHECK(p1.patches[i].polygon_m == p2.patches[i].polygon_m);
    CHECK(p1.patches[i].gamma >= 0.5);
    CHECK(p1.patches[i].gamma <= 1.0);
    if (i > 0) CHECK(p1.patches[i - 1].ice <= p1.patches[i].ice);   // ordered by ice handle
  }
  for (std::int64_t i = 0; i < c1.size(); ++i) {
    CHECK(c1.impulse_limit_Ns(i) == c2.impulse_limit_Ns(i));
    CHECK(c1.patch_id(i) == c2.patch_id(i));
  }
}
