// Example of embedding icetank in a user's control system (like the original tool's DP interface):
// load a scenario, attach a user-written controller, step, read state and loads.
// Usage: embed_dp SCENARIO.xml STEPS
#include "io/scenario_reader.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/step/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

namespace {
// A user's heading-and-position keeper: proportional-derivative on the error to the start pose.
class MyController final : public icetank::VesselController {
 public:
  icetank::ThrustCommand update(const icetank::VesselMeasurement& m, double) override {
    if (!started_) {
      home_ = m.position_m;
      heading_ = m.rpy_rad.z();
      started_ = true;
    }
    icetank::ThrustCommand c;
    const double h = m.rpy_rad.z();
    const double ex = home_.x() - m.position_m.x(), ey = home_.y() - m.position_m.y();
    const double surge_err = std::cos(h) * ex + std::sin(h) * ey, sway_err = -std::sin(h) * ex + std::cos(h) * ey;
    const double surge_v = std::cos(h) * m.velocity_mps.x() + std::sin(h) * m.velocity_mps.y();
    const double sway_v = -std::sin(h) * m.velocity_mps.x() + std::cos(h) * m.velocity_mps.y();
    c.surge_N = gain_ * surge_err - 20 * gain_ * surge_v;
    c.sway_N = gain_ * sway_err - 20 * gain_ * sway_v;
    c.yaw_Nm = 100 * gain_ * (heading_ - h) - 2000 * gain_ * m.angular_velocity_radps.z();
    ++calls;
    return c;
  }
  int calls = 0;

 private:
  bool started_ = false;
  Eigen::Vector3d home_;
  double heading_ = 0, gain_ = 1e3;
};
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: embed_dp SCENARIO.xml STEPS\n");
    return 2;
  }
  icetank::Runtime runtime(1);
  icetank::Scenario scenario = icetank::readScenarioFile(argv[1]);
  icetank::SimulationOptions options;
  options.write_output = false;
  icetank::Simulation sim(scenario, options);
  auto controller = std::make_shared<MyController>();
  sim.setController(controller);
  const long steps = std::atol(argv[2]);
  for (long k = 0; k < steps; ++k) sim.step();
  const icetank::StepRecord& r = sim.lastRecord();
  std::printf("controller calls %d, t = %.3f s, vessel at (%.4f, %.4f, %.4f) m, thrust (%.1f, %.1f) N\n",
              controller->calls, r.time_s, r.position_m.x(), r.position_m.y(), r.position_m.z(),
              r.thrust_force_N.x(), r.thrust_force_N.y());
  return controller->calls == steps ? 0 : 1;
}
