#pragma once
// Mooring spread: lines from fairleads on the vessel to anchors, as linear springs or quasi-static elastic-free
// catenaries, giving a load on the vessel through the same external-load path as thrust (Sec. 3.1).
#include "kernels/types/scenario.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace icetank {

struct MooringLoad {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();    // world frame, on the vessel
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();  // about the vessel centre of mass
};

class MooringSpread {
 public:
  // fairleads are given in the vessel body frame (after the centre-of-mass shift); the initial pose fixes
  // each linear spring's unstretched length so that the spread starts at its pretension.
  MooringSpread(std::vector<MooringLine> lines, const Eigen::Vector3d& position_m, const Eigen::Quaterniond& q);
  MooringLoad load(const Eigen::Vector3d& position_m, const Eigen::Quaterniond& q) const;
  // Horizontal stiffness matrix (2x2, N/m) of the spread at a pose, by central differences.
  Eigen::Matrix2d horizontalStiffness(const Eigen::Vector3d& position_m, const Eigen::Quaterniond& q) const;

 private:
  std::vector<MooringLine> lines_;
  std::vector<double> rest_length_m_;
};

// Horizontal tension [N] of an inextensible catenary of submerged weight w [N/m] and length L [m] whose ends
// are `horizontal_m` apart and `vertical_m` apart (fairlead above anchor), with the part on the sea bed lying
// slack. Solved by bisection on the catenary parameter a = H / w.
double catenaryHorizontalTension(double w_Npm, double length_m, double horizontal_m, double vertical_m);

}  // namespace icetank
