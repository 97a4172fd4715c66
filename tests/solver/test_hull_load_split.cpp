// The hull load split (solver/hull_load_split.hpp): regions of the built-in ship hull against its design
// geometry, and hand-made contacts whose parts are known, against the total of vesselContactLoad.
#include "scenarios/scene/hulls.hpp"
#include "solver/hull_load_split.hpp"
#include "solver_test_scene.hpp"
#include "kernels/math/constants.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace icetank;

namespace {

// A world whose vessel (rigid 1) is the built-in ship hull, at the mesh frame (CoM offset ignored: the split
// only needs the pose), a level-ice body (rigid 2) and two floes of thickness 0.8 m.
struct ShipScene {
  World world = test::makeGroundWorld({0, 0, -9.81});
  std::shared_ptr<const TriangleMesh> mesh;
  ShipScene() {
    HullMeshes hull = makeShipHull(100, 20, 7, 12, 25, 30);
    mesh = std::make_shared<const TriangleMesh>(std::move(hull.fluid));
    RigidBody vessel;
    vessel.name = "vessel";
    vessel.role = BodyRole::Vessel;
    vessel.motion = MotionType::Dynamic;
    vessel.setMass(1e7, {1e9, 1e9, 1e9});
    vessel.fluid_mesh = mesh;
    world.bodies.push_back(vessel);
    world.vessel = 1;
    RigidBody sheet;
    sheet.name = "level ice";
    sheet.role = BodyRole::LevelIce;
    world.bodies.push_back(sheet);
    test::addBoxFloe(world, {40, 12, -0.3}, 4, 4, 0.8);
    test::addBoxFloe(world, {0, 0, -7.5}, 4, 4, 0.8);
  }
};

}  // namespace

TEST_CASE("Hull regions of the ship hull follow its waterline entrance", "[hull_load_split]") {
  const ShipScene s;
  const HullSlicer slicer(s.mesh);
  const HullRegions r = HullRegions::fromWaterline(slicer, s.world.bodies[1], 0.0);
  // Oracle: the stem is at x = L/2 (mesh origin at midship) and the wedge entrance of half-angle alpha reaches
  // the half-breadth B/2 after (B/2) / tan(alpha) (hulls.hpp).
  const double entrance_m = 10.0 / std::tan(30 * kPi / 180);
  CHECK(r.stem_x_m == Approx(50.0).margin(1e-6));
  CHECK(r.shoulder_x_m == Approx(50.0 - entrance_m).margin(0.05 * entrance_m));
  CHECK(r.bow_x_m == Approx(0.5 * (r.stem_x_m + r.shoulder_x_m)));
}

TEST_CASE("Each vessel contact falls into exactly one partner and one region part", "[hull_load_split]") {
  ShipScene s;
  const HullSlicer slicer(s.mesh);
  const HullRegions regions = HullRegions::fromWaterline(slicer, s.world.bodies[1], 0.0);
  const BodyHandle vessel = rigidHandle(1), sheet = rigidHandle(2), ground = rigidHandle(0);
  const double dt_s = 0.02;
  // Contacts (normal from a to b), each with a distinct impulse so that every part's sum is unambiguous:
  //   0: stem against the sheet (bow), 1e3 Ns, at its limit
  //   1: sheet against the shoulder (the vessel is body b), 2e3 Ns, below its limit
  //   2: floe 0 at the water line on the side, 4e3 Ns
  //   3: floe 1 under the flat bottom, 8e3 Ns (submerged, bottom)
  //   4: the ground (a wall) against the side, 16e3 Ns: a region, but no ice partner
  //   5: floe 0 against the sheet: not a vessel contact, ignored
  //   6: floe 0 under the sloping stem (hull face turned down, but forward of the shoulder: bow), 64e3 Ns
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(), ez = Eigen::Vector3d::UnitZ();
  std::vector<test::ContactSpec> specs(7);
  specs[0] = {vessel, sheet, {49.5, 0, -0.2}, {49.5, 0, -0.2}, ex, 0, 0, ContactPair::IceStructure, 1e3};
  specs[1] = {sheet, vessel, {34, 9, -0.2}, {34, 9, -0.2}, Eigen::Vector3d(-1, -1, 0).normalized(), 0, 1,
              ContactPair::IceStructure, 1e4};
  specs[2] = {vessel, floeHandle(0), {20, 10, -0.3}, {20, 10, -0.3}, ey, 0, 2, ContactPair::IceStructure};
  specs[3] = {floeHandle(1), vessel, {0, 0, -7}, {0, 0, -7}, ez, 0, 3, ContactPair::IceStructure};
  specs[4] = {vessel, ground, {-10, 10, -2}, {-10, 10, -2}, ey, 0, 4, ContactPair::IceBoundary};
  specs[5] = {floeHandle(0), sheet, {42, 12, -0.3}, {42, 12, -0.3}, ex, 0, 5, ContactPair::IceIce};
  specs[6] = {vessel, floeHandle(0), {46, 0, -0.5}, {46, 0, -0.5}, Eigen::Vector3d(0.42, 0, -0.9).normalized(), 0, 6,
              ContactPair::IceStructure};
  ContactBuffers c;
  test::setContacts(c, specs);
  const double impulse_Ns[7] = {1e3, 2e3, 4e3, 8e3, 16e3, 32e3, 64e3};
  for (std::int64_t i = 0; i < 7; ++i) c.impulse_normal_Ns(i) = impulse_Ns[i];
  c.impulse_tangent1_Ns(2) = 0.5e3;   // friction counts with the contact's parts
  // Forces on the hull: +P n on b, -P n on a.
  const auto onHull = [&](int i) -> Eigen::Vector3d {
    Eigen::Vector3d p = c.impulse_normal_Ns(i) * load3(c.normal, i) + c.impulse_tangent1_Ns(i) * load3(c.tangent1, i);
    return (c.body_b(i) == vessel ? p : Eigen::Vector3d(-p)) / dt_s;
  };
  const HullLoadSplit split = splitHullLoad(s.world, c, regions, dt_s);
  const auto same = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() <= 1e-9 * (1 + b.norm()); };
  CHECK(same(split.sheet_N, onHull(0) + onHull(1)));
  CHECK(same(split.pieces_N, onHull(2) + onHull(6)));
  CHECK(same(split.submerged_N, onHull(3)));
  CHECK(same(split.limited_N, onHull(0)));
  CHECK(same(split.bow_N, onHull(0) + onHull(6)));
  CHECK(same(split.shoulder_N, onHull(1)));
  CHECK(same(split.side_N, onHull(2) + onHull(4)));
  CHECK(same(split.bottom_N, onHull(3)));
  // Conservation: the region parts add up to the total load on the hull.
  Eigen::Vector3d total_N, torque_Nm;
  vesselContactLoad(s.world, c, dt_s, total_N, torque_Nm);
  CHECK(same(split.bow_N + split.shoulder_N + split.side_N + split.bottom_N, total_N));
  CHECK(same(split.sheet_N + split.pieces_N + split.submerged_N + onHull(4), total_N));
}
