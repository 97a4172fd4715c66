#pragma once
// Built-in dynamic positioning controller: PID on surge, sway and yaw errors expressed in the vessel frame,
// acting on a smoothed set-point from a second-order reference filter, with thrust limits per DOF and
// anti-windup (the integral is frozen while a DOF saturates).
#include "kernels/types/scenario.hpp"
#include "scenarios/vessel_control/controller.hpp"

namespace icetank {

class DpController final : public VesselController {
 public:
  explicit DpController(const DpSpec& spec);
  ThrustCommand update(const VesselMeasurement& m, double dt_s) override;
  // Moves the set-point (x [m], y [m], heading [rad]); the reference filter makes the transition smooth.
  void setSetpoint(const Eigen::Vector3d& setpoint) { spec_.setpoint = setpoint; }
  const Eigen::Vector3d& reference() const { return ref_; }
  bool saveState(StateWriter& out) const override;
  void loadState(StateReader& in) override;

 private:
  DpSpec spec_;
  bool started_ = false;
  Eigen::Vector3d ref_ = Eigen::Vector3d::Zero();       // filtered set-point, world (x, y, heading)
  Eigen::Vector3d ref_rate_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();  // vessel-frame error integral
};

// Wraps an angle to (-pi, pi].
double wrapAngle(double a_rad);

}  // namespace icetank
