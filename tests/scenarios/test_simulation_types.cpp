// The simulation types end to end (issue 6): open-water towing, DP, mooring, built-in scenarios, and
// bit-identical results at 1 and 2 threads.
#include <catch2/catch.hpp>

#include "io/result_reader.hpp"
#include "kernels/math/orientation.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/step/simulation.hpp"
#include "tests/scenarios/no_output.hpp"
#include "scenarios/vessel_control/dp_controller.hpp"
#include "tests/scenarios/open_water_box.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <unistd.h>
#include <filesystem>

using namespace icetank;

namespace {
using test::openWaterBox;
}  // namespace

TEST_CASE("open-water towing: the joint force equals the drag law's force at steady speed", "[scenarios][towing]") {
  Scenario sc = openWaterBox();
  sc.scene.type.kind = SimulationType::Kind::Towing;
  sc.scene.type.towing.speed_mps = 1.5;
  Simulation sim(sc, test::noOutput(400));
  sim.run();
  const double rho = sc.scene.fluid.density_kgpm3, v = 1.5, L = 100, B = 20, T = 8;
  // Drag law of the fluid model: F = 1/2 rho v^2 (C_d A_proj + C_s A_wetted); the front face meets the flow.
  const double drag = 0.5 * rho * v * v *
                      (sc.scene.fluid.form_drag_coefficient * B * T +
                       sc.scene.fluid.skin_drag_coefficient * (L * B + 2 * (L + B) * T));
  const StepRecord& r = sim.lastRecord();
  CHECK(r.velocity_mps.x() == Approx(v).epsilon(1e-9));
  CHECK(r.joint_force_N.x() == Approx(drag).epsilon(2e-3));   // the joint pulls against the drag
  CHECK(std::abs(r.joint_force_N.y()) < 1e-6 * drag);
}

TEST_CASE("DP in open water under a constant current holds position and heading", "[scenarios][dp]") {
  Scenario sc = openWaterBox();
  sc.simulation.time_step_s = 0.1;
  sc.scene.fluid.current_mps = {0.3, 0.15, 0};
  sc.scene.type.kind = SimulationType::Kind::Dp;
  DpSpec& dp = sc.scene.type.dp;
  dp.setpoint = {500, 0, 0};
  // Tuned for m = 1.64e7 kg, I_z = 1.4e10 kg m^2: natural frequency 0.05 rad/s, damping 0.9.
  dp.kp = {4.1e4, 4.1e4, 3.5e7};
  dp.kd = {1.5e6, 1.5e6, 1.3e9};
  dp.ki = {2e2, 2e2, 1.7e5};
  dp.max_thrust = {2e6, 2e6, 2e9};
  dp.reference_filter_period_s = 60;
  Simulation sim(sc, test::noOutput(6000));
  sim.run();
  const StepRecord& r = sim.lastRecord();
  const double length_m = 100;
  CHECK(std::hypot(r.position_m.x() - 500, r.position_m.y()) < 0.01 * length_m);
  CHECK(std::abs(wrapAngle(r.rpy_rad.z())) < M_PI / 180);
  CHECK(r.thrust_force_N.x() < 0);   // the thrusters push against the current
}

TEST_CASE("DP follows a set-point step without overshoot above 20 %", "[scenarios][dp]") {
  Scenario sc = openWaterBox();
  sc.simulation.time_step_s = 0.1;
  sc.scene.type.kind = SimulationType::Kind::Dp;
  DpSpec& dp = sc.scene.type.dp;
  dp.setpoint = {520, 0, 0};   // a 20 m step from the start position
  dp.kp = {4.1e4, 4.1e4, 3.5e7};
  dp.kd = {1.5e6, 1.5e6, 1.3e9};
  dp.ki = {2e2, 2e2, 1.7e5};
  dp.max_thrust = {2e6, 2e6, 2e9};
  dp.reference_filter_period_s = 60;
  Simulation sim(sc, test::noOutput(6000));
  double max_x = 0;
  for (int k = 0; k < 6000; ++k) {
    sim.step();
    max_x = std::max(max_x, sim.lastRecord().position_m.x() - 500);
  }
  CHECK(sim.lastRecord().position_m.x() - 500 == Approx(20).margin(0.2));
  CHECK(max_x < 24.0);
}

TEST_CASE("mooring: the static offset under a constant force matches the spread's stiffness", "[scenarios][mooring]") {
  Scenario sc = openWaterBox();
  sc.simulation.time_step_s = 0.1;
  sc.scene.type.kind = SimulationType::Kind::Moored;
  const double k = 2e5, T0 = 1e5, R = 300;
  for (int i = 0; i < 4; ++i) {
    const double a = i * M_PI / 2;
    MooringLine l;
    l.anchor_m = {500 + R * std::cos(a), R * std::sin(a), -1};
    l.fairlead_body_m = {0, 0, 0};
    l.stiffness_Npm = k;
    l.pretension_N = T0;
    sc.scene.type.mooring.push_back(l);
  }
  // Linear springs along x and y: K_xx = 2 k + 2 T0 / R (the transverse lines add their geometric stiffness).
  const double K = 2 * k + 2 * T0 / R, F = 5e4;
  Simulation sim(sc, test::noOutput(3000));
  ThrustCommand push;
  push.surge_N = F;
  sim.setThrust(push);
  // Quadratic drag hardly damps the slow surge oscillation (period 2 pi sqrt(m / K) = 40 s), so the static
  // offset is the centre of the oscillation: the mean of its extremes over the last two periods.
  double x_min = 1e300, x_max = -1e300, f_min = 1e300, f_max = -1e300;
  for (int n = 0; n < 3000; ++n) {
    sim.step();
    if (n < 2000) continue;
    const StepRecord& r = sim.lastRecord();
    x_min = std::min(x_min, r.position_m.x() - 500);
    x_max = std::max(x_max, r.position_m.x() - 500);
    f_min = std::min(f_min, r.mooring_force_N.x());
    f_max = std::max(f_max, r.mooring_force_N.x());
  }
  CHECK(0.5 * (x_min + x_max) == Approx(F / K).epsilon(0.02));
  CHECK(0.5 * (f_min + f_max) == Approx(-F).epsilon(0.02));
}

TEST_CASE("every built-in scenario validates and runs a few steps", "[scenarios][builtin]") {
  for (const BuiltinScenario& b : builtinScenarios()) {
    INFO(b.name);
    const Scenario sc = loadScenario(b.name);
    Simulation sim(sc, test::noOutput(3));
    sim.run();
    CHECK(sim.stepsDone() == 3);
    CHECK(std::isfinite(sim.lastRecord().kinetic_energy_J));
  }
}

TEST_CASE("the default scenario gives bit-identical HDF5 time series at 1 and 2 threads", "[scenarios][determinism]") {
  Runtime* rt = Runtime::instance();
  REQUIRE(rt != nullptr);
  const int threads_before = rt->threads();
  const Scenario sc = loadScenario("default");
  const auto dir = std::filesystem::temp_directory_path() / ("icetank_det_" + std::to_string(::getpid()));
  std::uint64_t hash[2];
  for (int t = 1; t <= 2; ++t) {
    rt->setThreads(t);
    SimulationOptions o;
    o.output_directory = (dir / ("t" + std::to_string(t))).string();
    o.steps = 250;
    Simulation sim(sc, o);
    sim.run();
    sim.finish();
    hash[t - 1] = sim.stateHash();
  }
  rt->setThreads(threads_before);
  CHECK(hash[0] == hash[1]);
  ResultReader a((dir / "t1" / "result.h5").string()), b((dir / "t2" / "result.h5").string());
  const auto names = a.seriesNames();
  REQUIRE(!names.empty());
  CHECK(names == b.seriesNames());
  for (const std::string& n : names) {
    INFO(n);
    const Series sa = a.series("/timeseries/" + n), sb = b.series("/timeseries/" + n);
    REQUIRE(sa.values.size() == sb.values.size());
    CHECK(std::memcmp(sa.values.data(), sb.values.data(), sa.values.size() * sizeof(double)) == 0);
  }
  std::filesystem::remove_all(dir);
}
