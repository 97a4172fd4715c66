// The towing carriage brakes over <stop_time_s> (scenarios/vessel_control/carriage.hpp; issue 17, item 3).
// Oracles: the speed profile by hand; the joint force while braking from Newton's second law, F = m dv/dt +
// R(v) with the drag law's resistance R(v) = R0 (v / v0)^2, so -m a <= F <= R0; and the one-step stop of the
// paper's simulator, F = -m v / dt, to show what the braking removes.
#include <catch2/catch.hpp>

#include "scenarios/step/simulation.hpp"
#include "scenarios/vessel_control/carriage.hpp"
#include "tests/scenarios/open_water_box.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace icetank;

TEST_CASE("the carriage keeps its speed up to the braking point, then slows by v/T per second", "[scenarios][towing]") {
  TowingSpec t;
  t.speed_mps = 0.3;
  t.distance_m = 8;
  t.stop_time_s = 2;
  // Braking covers v T / 2 = 0.3 m, so it starts at 7.7 m.
  CHECK(t.brakingStart_m() == Approx(7.7).epsilon(1e-15));
  CHECK(carriageSpeedNext_mps(t, 7.69, 0.3, 0.01) == 0.3);
  CHECK(carriageSpeedNext_mps(t, 7.70, 0.3, 0.01) == Approx(0.3 - 0.15 * 0.01).epsilon(1e-15));
  CHECK(carriageSpeedNext_mps(t, 7.9, 0.001, 0.01) == 0.0);   // never negative
  t.stop_time_s = 0;   // the paper's instantaneous stop
  CHECK(t.brakingStart_m() == 8.0);
  CHECK(carriageSpeedNext_mps(t, 7.99, 0.3, 0.01) == 0.3);
  CHECK(carriageSpeedNext_mps(t, 8.0, 0.3, 0.01) == 0.0);
  t.stop_time_s = 100;   // longer than the whole tow: braking from the start
  CHECK(t.brakingStart_m() == 0.0);
}

namespace {
// A 100 x 20 x 8 m box hull towed at v0 in open water; the per-step joint force x and vessel speed.
struct Tow {
  double mass_kg = 0, x0_m = 0, x_end_m = 0;
  std::vector<double> force_N, speed_mps;
};
Tow towAndStop(double v0, double distance_m, double stop_time_s, double dt_s, std::int64_t steps) {
  Scenario sc = test::openWaterBox(dt_s);
  sc.scene.type.kind = SimulationType::Kind::Towing;
  sc.scene.type.towing.speed_mps = v0;
  sc.scene.type.towing.distance_m = distance_m;
  sc.scene.type.towing.stop_time_s = stop_time_s;
  SimulationOptions o;
  o.write_output = false;
  o.steps = steps;
  Simulation sim(sc, o);
  Tow tow;
  tow.mass_kg = sim.sceneInfo().vessel_mass_kg;
  tow.x0_m = sim.world().vesselBody()->position_m.x();
  for (std::int64_t k = 0; k < steps; ++k) {
    sim.step();
    tow.force_N.push_back(sim.lastRecord().joint_force_N.x());
    tow.speed_mps.push_back(sim.lastRecord().velocity_mps.x());
  }
  tow.x_end_m = sim.lastRecord().position_m.x();
  return tow;
}
}  // namespace

TEST_CASE("braking over stop_time_s bounds the joint force by m a of the deceleration", "[scenarios][towing]") {
  const double v0 = 1.5, T = 4, dt = 0.05;
  const double distance = v0 * 10 + 0.5 * v0 * T;   // 10 s of steady tow, then 4 s of braking
  const Tow tow = towAndStop(v0, distance, T, dt, 320);
  const double m_a = tow.mass_kg * v0 / T;   // the analytic braking force
  const std::size_t brake0 = static_cast<std::size_t>(10 / dt);   // first braking step (to within one)
  const double resistance0 = tow.force_N[brake0 - 10];            // steady tow: the joint force is R(v0) > 0
  REQUIRE(resistance0 > 0);
  // Over the braking and after it (the first steps may still settle in heave, which the joint leaves free).
  const auto [lo, hi] = std::minmax_element(tow.force_N.begin() + static_cast<std::ptrdiff_t>(brake0 - 10), tow.force_N.end());
  CHECK(*lo >= -m_a * (1 + 1e-6));
  CHECK(*hi <= resistance0 * (1 + 1e-2));
  CHECK(*lo <= -0.9 * m_a + resistance0);   // braking does load the joint
  // Half-way through braking, v = v0 / 2: F = R0 / 4 - m a (quadratic drag law).
  const std::size_t mid = brake0 + static_cast<std::size_t>(T / 2 / dt);
  CHECK(tow.speed_mps[mid] == Approx(v0 / 2).margin(v0 * dt / T + 1e-12));
  const double v_mid = tow.speed_mps[mid];
  CHECK(tow.force_N[mid] == Approx(resistance0 * (v_mid / v0) * (v_mid / v0) - m_a).margin(0.01 * m_a));
  // At rest after braking, where the scenario says: distance_m from the start, to within one step's travel.
  CHECK(tow.speed_mps.back() == 0.0);
  CHECK(tow.x_end_m - tow.x0_m == Approx(distance).margin(v0 * dt));
}

TEST_CASE("stop_time_s = 0 stops in one step with the spike m v / dt", "[scenarios][towing]") {
  const double v0 = 1.5, dt = 0.05;
  const Tow tow = towAndStop(v0, v0 * 5, 0.0, dt, 140);
  const double spike = tow.mass_kg * v0 / dt;
  const double lo = *std::min_element(tow.force_N.begin(), tow.force_N.end());
  CHECK(lo == Approx(-spike).epsilon(0.02));   // what the braking of the test above removes: 30 x m a here
}
