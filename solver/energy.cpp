#include "solver/energy.hpp"

#include "kernels/parallel.hpp"

namespace icetank {

double kineticEnergy(const World& world) {
  const FloeBuffers& f = world.floes;
  const auto v = f.velocity_mps;
  const auto w = f.angular_velocity_radps;
  const auto q = f.orientation;
  const auto inv_m = f.inv_mass_perkg;
  const auto inv_i = f.inv_inertia_body_perkgm2;
  double e = parallelReduceOrdered<double>(
      "icetank::energy::floes", f.size(), 0.0,
      [=](Index b, Index end) {
        double s = 0;
        for (Index i = b; i < end; ++i) {
          if (inv_m(i) <= 0) continue;
          const Eigen::Vector3d wb = loadQuat(q, i).conjugate() * load3(w, i);
          const Eigen::Vector3d ii = load3(inv_i, i).cwiseInverse();
          s += 0.5 * load3(v, i).squaredNorm() / inv_m(i) + 0.5 * wb.dot(ii.cwiseProduct(wb));
        }
        return s;
      },
      [](double a, double b) { return a + b; });
  for (const RigidBody& b : world.bodies) {
    if (!b.isDynamic()) continue;
    const Eigen::Vector3d wb = b.orientation.conjugate() * b.angular_velocity_radps;
    e += 0.5 * b.mass_kg * b.velocity_mps.squaredNorm() + 0.5 * wb.dot(b.inertia_body_kgm2.cwiseProduct(wb));
  }
  return e;
}

}  // namespace icetank
