// Mass properties of closed triangle meshes (Metrikin 2014, Sec. 4.1, steps 1-9).
#include "kernels/mass_properties.hpp"

#include "kernels/math/orientation.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace icetank {

namespace {

// Step 6 off-diagonal term (Tonon 2005): the bracket of
// I_ab = -(1/20) (2 a1 b1 + a2 b1 + a3 b1 + a1 b2 + 2 a2 b2 + a3 b2 + a1 b3 + a2 b3 + 2 a3 b3)
// for the tetrahedron with its fourth vertex at the origin.
double productBracket(const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, const Eigen::Vector3d& r3, int a, int b) {
  return 2 * r1[a] * r1[b] + r2[a] * r1[b] + r3[a] * r1[b] + r1[a] * r2[b] + 2 * r2[a] * r2[b] + r3[a] * r2[b] +
         r1[a] * r3[b] + r2[a] * r3[b] + 2 * r3[a] * r3[b];
}

}  // namespace

MeshMassProperties computeMassProperties(const TriangleMesh& mesh, double density_kgpm3) {
  // The paper puts every tetrahedron's apex at the mesh origin. Any apex gives the same exact result; we
  // take the mean vertex instead, because a mesh modelled far from its origin (a hull at x = 100 m) would
  // otherwise lose digits when step 8 subtracts the large parallel-axis term from a large Io.
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices_m) apex += v;
  if (!mesh.vertices_m.empty()) apex /= static_cast<double>(mesh.vertices_m.size());

  double volume = 0;                                  // step 3
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();   // step 4: sum of r_CoM,i V_i
  Eigen::Matrix3d io = Eigen::Matrix3d::Zero();       // step 7: unit-density inertia about the apex
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d r1 = mesh.vertices_m[t[0]] - apex;
    const Eigen::Vector3d r2 = mesh.vertices_m[t[1]] - apex;
    const Eigen::Vector3d r3 = mesh.vertices_m[t[2]] - apex;
    const double vt = r1.dot((r2 - r1).cross(r3 - r1)) / 6.0;                    // step 1
    const Eigen::Vector3d com_t = (r1 + r2 + r3) / 4.0;                          // step 2
    const Eigen::Vector3d d = r1.cwiseProduct(r1) + r2.cwiseProduct(r2) + r3.cwiseProduct(r3) +
                              r1.cwiseProduct(r2) + r1.cwiseProduct(r3) + r2.cwiseProduct(r3);   // step 5
    Eigen::Matrix3d it;                                                          // step 6, unit mass
    it(0, 0) = (d.y() + d.z()) / 10.0;
    it(1, 1) = (d.x() + d.z()) / 10.0;
    it(2, 2) = (d.x() + d.y()) / 10.0;
    it(0, 1) = it(1, 0) = -productBracket(r1, r2, r3, 0, 1) / 20.0;
    it(0, 2) = it(2, 0) = -productBracket(r1, r2, r3, 0, 2) / 20.0;
    it(1, 2) = it(2, 1) = -productBracket(r1, r2, r3, 1, 2) / 20.0;
    volume += vt;
    first_moment += com_t * vt;
    io += it * vt;
  }

  MeshMassProperties p;
  p.volume_m3 = volume;
  p.density_kgpm3 = density_kgpm3;
  p.mass_kg = density_kgpm3 * volume;
  const Eigen::Vector3d com = volume != 0 ? Eigen::Vector3d(first_moment / volume) : Eigen::Vector3d::Zero();
  p.center_of_mass_m = com + apex;
  // Step 8: parallel axis theorem from the apex to the centre of mass.
  p.inertia_about_com_kgm2 =
      density_kgpm3 * (io - volume * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose()));
  computePrincipalAxes(p);   // step 9
  return p;
}

void computePrincipalAxes(MeshMassProperties& props) {
  Eigen::Matrix3d inertia = props.inertia_about_com_kgm2;
  inertia = 0.5 * (inertia + inertia.transpose()).eval();
  const double diag_sum = inertia.diagonal().cwiseAbs().sum();
  const double off = std::max({std::abs(inertia(0, 1)), std::abs(inertia(0, 2)), std::abs(inertia(1, 2))});
  if (off <= 1e-12 * diag_sum) {
    // The paper's Jacobi iteration would stop here without a rotation: keep the mesh axes.
    props.principal_inertia_kgm2 = inertia.diagonal();
    props.principal_to_mesh.setIdentity();
    props.principal_to_mesh_q = Eigen::Quaterniond::Identity();
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  const Eigen::Matrix3d vectors = solver.eigenvectors();
  const Eigen::Vector3d values = solver.eigenvalues();
  // Greedy assignment of eigenvectors to mesh axes by the largest remaining |component| (deterministic).
  int axis_of_vector[3] = {-1, -1, -1};
  bool axis_taken[3] = {false, false, false};
  for (int round = 0; round < 3; ++round) {
    double best = -1;
    int bi = 0, bj = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (!axis_taken[i] && axis_of_vector[j] < 0 && std::abs(vectors(i, j)) > best)
          best = std::abs(vectors(i, j)), bi = i, bj = j;
    axis_taken[bi] = true;
    axis_of_vector[bj] = bi;
  }
  Eigen::Matrix3d r;
  for (int j = 0; j < 3; ++j) {
    const int i = axis_of_vector[j];
    r.col(i) = vectors.col(j) * (vectors(i, j) < 0 ? -1.0 : 1.0);
    props.principal_inertia_kgm2[i] = values[j];
  }
  // Right-handed frame (det R = +1): the third axis follows from the first two.
  r.col(2) = r.col(0).cross(r.col(1)).normalized();
  props.principal_to_mesh = r;
  props.principal_to_mesh_q = quaternionFromMatrix(r);
}

std::string inertiaTensorProblem(const Eigen::Matrix3d& inertia_kgm2) {
  const double scale = inertia_kgm2.cwiseAbs().maxCoeff();
  if (!(scale > 0) || !inertia_kgm2.allFinite()) return "the inertia tensor is zero or not finite";
  if ((inertia_kgm2 - inertia_kgm2.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    return "the inertia tensor is not symmetric (Ixy must equal Iyx, Ixz Izx, Iyz Izy)";
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia_kgm2).eigenvalues();
  if (!(m.minCoeff() > 0)) return "the inertia tensor is not positive definite (a principal moment is <= 0)";
  for (int k = 0; k < 3; ++k)
    if (m[k] > (m[(k + 1) % 3] + m[(k + 2) % 3]) * (1 + 1e-9))
      return "a principal moment exceeds the sum of the other two, which no mass distribution can give";
  return "";
}

MeshMassProperties applyExplicitMassProperties(const MeshMassProperties& from_mesh,
                                               const ExplicitMassProperties& given) {
  MeshMassProperties p = from_mesh;
  if (given.mass_kg > 0) {
    // Uniform density rho = m / V (Sec. 4.1 step 8): the tensor scales with the mass.
    if (from_mesh.mass_kg > 0) p.inertia_about_com_kgm2 *= given.mass_kg / from_mesh.mass_kg;
    p.mass_kg = given.mass_kg;
    p.density_kgpm3 = from_mesh.volume_m3 > 0 ? given.mass_kg / from_mesh.volume_m3 : 0.0;
  }
  if (given.center_of_gravity_m) {
    const Eigen::Vector3d d = *given.center_of_gravity_m - p.center_of_mass_m;
    p.inertia_about_com_kgm2 += p.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    p.center_of_mass_m = *given.center_of_gravity_m;
  }
  if (given.inertia_kgm2) {
    const std::string problem = inertiaTensorProblem(*given.inertia_kgm2);
    if (!problem.empty()) throw std::invalid_argument(problem);
    p.inertia_about_com_kgm2 = *given.inertia_kgm2;
  }
  computePrincipalAxes(p);
  return p;
}

}  // namespace icetank
