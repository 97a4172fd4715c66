#pragma once
// The vessel-control interface (Metrikin Sec. 3.1: the DP system interface through which a user's control
// system drives the simulated vessel). Each step the simulation hands the controller the measured state and
// loads; the controller returns surge, sway and yaw loads in the vessel frame, which are added to the other
// external loads (Sec. 5.3). The built-in DP controller (dp_controller.hpp) and user controllers of embedding
// programs implement it. Called once per step, outside any kernel, so a virtual call is fine here.
#include "kernels/state_stream.hpp"

#include <Eigen/Core>

namespace icetank {

// What a controller may measure, world frame unless noted.
struct VesselMeasurement {
  double time_s = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();        // centre of mass
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();           // roll, pitch, yaw
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d ice_force_N = Eigen::Vector3d::Zero();       // contact load of the last step
  Eigen::Vector3d ice_torque_Nm = Eigen::Vector3d::Zero();
};

// Thruster loads in the vessel frame: surge and sway force, yaw moment.
struct ThrustCommand {
  double surge_N = 0;
  double sway_N = 0;
  double yaw_Nm = 0;
};

class VesselController {
 public:
  virtual ~VesselController() = default;
  // Called at the start of every step with the state at the end of the previous one.
  virtual ThrustCommand update(const VesselMeasurement& m, double dt_s) = 0;
  // Checkpoints (docs/output.md): a controller saves the state it keeps between updates (integrators,
  // filters) and returns true. The default returns false: a run with such a controller writes no
  // checkpoint and says so, because a restart could not continue it exactly.
  virtual bool saveState(StateWriter& /*out*/) const { return false; }
  virtual void loadState(StateReader& in) { in.fail("this controller cannot be restored from a checkpoint"); }
};

}  // namespace icetank
