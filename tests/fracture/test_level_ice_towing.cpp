// The level-ice resistance measurement of docs/validation.md, end to end but short: the built-in
// level_icebreaker scenario (icebreaker towed at 2 m/s into 0.8 m level ice), the bow entering the ice.
// The full comparison with Lindqvist is too long for a unit test (scenarios/sweeps/lindqvist.xml); this suite
// guards what it rests on: the speed is held, the ice load starts when the bow reaches the edge, the sheet
// breaks at the stem, ice area is conserved by the breaking, and the bow-entry load is of the size of
// Lindqvist's breaking term. It runs the first 15 m of ice (under 1 s at 1 thread).
#include <catch2/catch.hpp>

#include "fracture/level_ice_resistance.hpp"
#include "kernels/geometry/polygon.hpp"
#include "level_icebreaker_hull.hpp"
#include "kernels/geometry/triangle_mesh.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/step/simulation.hpp"

#include <algorithm>
#include <cmath>

using namespace icetank;

namespace {


// The ice area: what is left of the sheets plus every floe [m^2].
double iceArea_m2(const World& w) {
  double a = 0;
  for (const LevelIce& l : w.level_ice) a += std::abs(signedArea(l.outline_m));
  for (std::int64_t i = 0; i < w.floes.size(); ++i) a += w.floes.area_m2(i);
  return a;
}

// Foremost x of the vessel's fluid mesh at height z (world): the stem where it cuts the plane z [m].
double stemX_m(const RigidBody& vessel, double z) {
  double best = -1e300;
  const TriangleMesh& m = *vessel.fluid_mesh;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = vessel.position_m + vessel.orientation * m.vertices_m[t[k]];
      const Eigen::Vector3d b = vessel.position_m + vessel.orientation * m.vertices_m[t[(k + 1) % 3]];
      if ((a.z() - z) * (b.z() - z) > 0 || a.z() == b.z()) continue;
      best = std::max(best, a.x() + (z - a.z()) / (b.z() - a.z()) * (b.x() - a.x()));
    }
  return best;
}

}  // namespace

TEST_CASE("a towed icebreaker breaks level ice at its stem at constant speed", "[fracture][lindqvist][towing]") {
  const Scenario sc = loadScenario("level_icebreaker");
  const double v = sc.scene.type.towing.speed_mps;
  REQUIRE(sc.scene.type.kind == SimulationType::Kind::Towing);
  const double dt = sc.simulation.time_step_s;
  SimulationOptions o;
  o.write_output = false;
  Simulation probe(sc, o);
  // Oracle for the start of the ice load: the stem, where it cuts the sheet's top plane, reaches the edge.
  const LevelIce& sheet = probe.world().level_ice.at(0);
  double edge_x = 1e300;
  for (const Eigen::Vector2d& p : sheet.outline_m) edge_x = std::min(edge_x, p.x());
  const double gap_m = edge_x - stemX_m(*probe.world().vesselBody(), sheet.top_z_m);
  REQUIRE(gap_m > 1.0);
  // Run until the bow is 15 m into the ice (most of the 17 m bow, none of the parallel body, is breaking).
  const double into_ice_m = 15.0;
  const auto steps = static_cast<std::int64_t>(std::ceil((gap_m + into_ice_m) / (v * dt)));
  o.steps = steps;
  Simulation sim(sc, o);
  const double area0 = iceArea_m2(sim.world());
  const double x0 = sim.world().vesselBody()->position_m.x();
  double first_load_x = -1, load_sum_N = 0;
  std::int64_t load_steps = 0;
  double max_speed_error = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    sim.step();
    const StepRecord& r = sim.lastRecord();
    max_speed_error = std::max(max_speed_error, std::abs(r.velocity_mps.x() - v));
    const double travel_m = r.position_m.x() - x0;
    if (first_load_x < 0 && r.contact_force_N.norm() > 0) first_load_x = travel_m;
    // Mean over bow penetration 10..15 m, the window the band below was read from.
    if (first_load_x > 0 && travel_m - first_load_x >= 10.0) {
      load_sum_N += -r.contact_force_N.x();
      ++load_steps;
    }
  }
  // Towing holds the speed (the joint removes every relative motion but heave).
  CHECK(max_speed_error < 1e-6);
  // No ice load before the stem reaches the edge, then at the first step that starts with the stem past it.
  // Contacts are found on the poses before the step's position update and the record holds the pose after
  // it, hence gap + v dt .. gap + 2 v dt (1 cm: the hull heaves by millimetres before the contact).
  REQUIRE(first_load_x > 0);
  CHECK(first_load_x >= gap_m + v * dt - 0.01);
  CHECK(first_load_x <= gap_m + 2 * v * dt + 0.01);

  // The sheet breaks, repeatedly, by bending or splitting (a sheet never "crushes" to flakes only).
  const auto& events = sim.fractureEvents();
  std::size_t sheet_events = 0;
  for (const FractureEvent& e : events) {
    if (e.level_ice < 0) continue;
    ++sheet_events;
    CHECK(e.level_ice == 0);
    CHECK(e.mode != FractureEvent::Mode::Crushing);
  }
  CHECK(sheet_events >= 3);
  // Ice area: the sheet loses what the new floes gain, less the deleted flakes (each < 0.32 m^2 at
  // geometric scale 40, at most 2 N_wedges = 10 pieces per event).
  const double area1 = iceArea_m2(sim.world());
  const double flake_m2 = 2e-4 * 40 * 40;
  CHECK(area1 <= area0 * (1 + 1e-12));
  CHECK(area1 >= area0 - static_cast<double>(events.size()) * 10 * flake_m2);

  // The bow-entry load against Lindqvist's breaking term (R_c + R_b)(1 + 1.4 v / sqrt(g h)): the broken ice
  // has not reached the flat bottom yet. In the nine seed-19 runs of docs/validation.md (converged defaults,
  // sheet-load and edge patches) this ratio lies in 0.32 .. 0.55, 0.44 for this case (before those patches, at
  // 20 fixed iterations: 0.34 .. 0.62, 0.50; the low 1.1 m values rest on 3 - 4 breaks in the window). The
  // band [0.3, 1.0] guards the breaking pipeline (patch loads, fracture thresholds, the Lindqvist function),
  // not the model's accuracy; tests/fracture/test_level_ice_guard.cpp guards the validated steady load.
  REQUIRE(load_steps > 0);
  const double entry_load_N = load_sum_N / static_cast<double>(load_steps);
  const LindqvistHull hull = test::levelIcebreakerHull();
  LindqvistIce ice;
  ice.thickness_m = sc.scene.ice.thickness_m.value;
  const LindqvistResistance lq = lindqvistResistance(hull, ice, v);
  const double breaking_N = (lq.crushing_N + lq.bending_N) * (1 + 1.4 * v / std::sqrt(9.81 * ice.thickness_m));
  INFO("bow-entry ice load " << entry_load_N << " N, Lindqvist breaking term " << breaking_N << " N");
  CHECK(entry_load_N > 0.3 * breaking_N);
  CHECK(entry_load_N < 1.0 * breaking_N);
}
