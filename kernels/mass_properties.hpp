#pragma once
// Mass properties of a closed triangle mesh (Metrikin 2014, Sec. 4.1, steps 1-9): signed tetrahedra with
// their apex at the mesh origin, Tonon's (2005) closed-form tetrahedron inertia, the parallel axis theorem,
// and the principal axes of the inertia tensor about the centre of mass. Beyond the paper, a scenario may
// give the mass, the centre of gravity and the inertia tensor explicitly (applyExplicitMassProperties).
#include "kernels/geometry/triangle_mesh.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace icetank {

struct MeshMassProperties {
  double volume_m3 = 0;                                          // enclosed volume (> 0 for outward winding)
  double density_kgpm3 = 0;                                      // uniform density the tensor refers to
  double mass_kg = 0;                                            // density * volume
  Eigen::Vector3d center_of_mass_m = Eigen::Vector3d::Zero();   // mesh frame
  Eigen::Matrix3d inertia_about_com_kgm2 = Eigen::Matrix3d::Zero();   // about the CoM, mesh axes
  Eigen::Vector3d principal_inertia_kgm2 = Eigen::Vector3d::Zero();   // moments about principal axes 0, 1, 2
  // Columns are the principal axes in mesh coordinates: v_mesh = R v_principal, det R = +1, and
  // inertia_about_com = R diag(principal_inertia) R^T.
  Eigen::Matrix3d principal_to_mesh = Eigen::Matrix3d::Identity();
  Eigen::Quaterniond principal_to_mesh_q = Eigen::Quaterniond::Identity();   // the same rotation (Alg. 1)
};

// Sec. 4.1 steps 1-9 for a closed, outward-wound mesh of uniform density [kg/m^3] (steps 1-8 are exact for
// a polyhedron; step 9 uses Eigen's SelfAdjointEigenSolver in place of the paper's Jacobi iteration).
MeshMassProperties computeMassProperties(const TriangleMesh& mesh, double density_kgpm3);

// The principal frame of an inertia tensor [kg m^2] (step 9 alone), filling principal_inertia_kgm2,
// principal_to_mesh and principal_to_mesh_q of `props` from its inertia_about_com_kgm2.
//
// Axis order and signs are chosen so that the body frame stays as close to the mesh frame as the tensor
// allows: principal axis k is the eigenvector closest to mesh axis k, pointing to its positive side (a ship
// mesh with x forward keeps x forward). A tensor that is already diagonal to the paper's Jacobi threshold
// (off-diagonal < 1e-12 * sum |diagonal|) keeps the mesh axes exactly, which also settles the arbitrary basis
// of equal moments (cylinders, cubes).
void computePrincipalAxes(MeshMassProperties& props);

// Scenario values that replace what the mesh gives (VesselSpec: mass_kg, center_of_gravity_m, inertia_kgm2).
struct ExplicitMassProperties {
  double mass_kg = 0;                                    // > 0: replaces density * volume; 0: keep
  std::optional<Eigen::Vector3d> center_of_gravity_m;    // mesh frame
  std::optional<Eigen::Matrix3d> inertia_kgm2;           // about the centre of gravity, mesh axes
};

// Applies the explicit values to mesh-derived properties and recomputes the principal frame:
// a given mass scales the mesh tensor by mass / mesh mass (uniform density, the paper's rho = m / V); a given
// centre of gravity without a tensor moves the reference point of the mesh tensor there by the parallel axis
// theorem; a given tensor replaces the result. Throws std::invalid_argument for a tensor that is not
// symmetric positive definite or violates the triangle inequality of principal moments (the scenario reader
// reports these as InputError before they get here).
MeshMassProperties applyExplicitMassProperties(const MeshMassProperties& from_mesh,
                                               const ExplicitMassProperties& given);

// Checks a user inertia tensor [kg m^2]: symmetric (to 1e-9 relative), positive definite, and every principal
// moment at most the sum of the other two (a physical mass distribution). Returns "" or what is wrong.
std::string inertiaTensorProblem(const Eigen::Matrix3d& inertia_kgm2);

}  // namespace icetank
