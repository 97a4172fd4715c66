#pragma once
// Small scenes for the solver tests: a static ground, box floes, contacts of a box's bottom corners against a
// plane (computed analytically every step, so the solver is tested without the narrow phase), a plain
// semi-implicit Euler step, and a state hash. Header-only: shared by the suites of tests/solver/.
#include "collision/contacts.hpp"
#include "kernels/world/world.hpp"
#include "solver/contact_solver.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <tuple>
#include <vector>

namespace icetank::test {

// A world with gravity g and one static ground body (rigid index 0) whose top face is z = 0.
inline World makeGroundWorld(const Eigen::Vector3d& gravity_mps2) {
  World w;
  w.env.gravity_mps2 = gravity_mps2;
  RigidBody ground;
  ground.name = "ground";
  ground.motion = MotionType::Static;
  ground.setMass(0, Eigen::Vector3d::Zero());
  w.bodies.push_back(ground);
  for (auto& c : w.contact) c = ContactProperties{0.5, 0.3, 0.0};
  return w;
}

// Appends a box floe of size lx x ly x h centred at `centre_m` (z is the prism centre); returns its index.
inline std::int64_t addBoxFloe(World& w, const Eigen::Vector3d& centre_m, double lx, double ly, double h,
                               const Eigen::Vector3d& velocity_mps = Eigen::Vector3d::Zero()) {
  FloeSpec s;
  const double x = centre_m.x(), y = centre_m.y();
  s.outline_world_m = {{x - lx / 2, y - ly / 2}, {x + lx / 2, y - ly / 2}, {x + lx / 2, y + ly / 2}, {x - lx / 2, y + ly / 2}};
  s.thickness_m = h;
  s.center_z_m = centre_m.z();
  s.velocity_mps = velocity_mps;
  w.floes.append({s});
  return w.floes.size() - 1;
}

// One contact row to append (world frame).
struct ContactSpec {
  BodyHandle a = 0, b = 0;
  Eigen::Vector3d point_a_m, point_b_m, normal;
  double depth_m = 0;
  std::uint32_t feature = 0;
  ContactPair kind = ContactPair::IceIce;
  double limit_Ns = kUnlimitedImpulse;
  std::uint8_t position_correction = 1;
};

// Rebuilds `contacts` from specs, carrying the accumulated impulses of rows with the same (a, b, feature)
// over from the previous contents (warm starting, as the narrow phase does by feature id).
inline void setContacts(ContactBuffers& contacts, const std::vector<ContactSpec>& specs) {
  std::map<std::tuple<BodyHandle, BodyHandle, std::uint32_t>, Eigen::Vector3d> previous;
  for (std::int64_t i = 0; i < contacts.size(); ++i)
    previous[{contacts.body_a(i), contacts.body_b(i), contacts.feature_id(i)}] = {
        contacts.impulse_normal_Ns(i), contacts.impulse_tangent1_Ns(i), contacts.impulse_tangent2_Ns(i)};
  contacts.resize(static_cast<std::int64_t>(specs.size()));
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const auto i = static_cast<std::int64_t>(k);
    const ContactSpec& s = specs[k];
    contacts.body_a(i) = s.a;
    contacts.body_b(i) = s.b;
    store3(contacts.point_a_m, i, s.point_a_m);
    store3(contacts.point_b_m, i, s.point_b_m);
    store3(contacts.normal, i, s.normal);
    // Tangents along world x and y where the normal allows (the friction tests rely on the basis).
    Eigen::Vector3d t1 = Eigen::Vector3d::UnitX() - s.normal.x() * s.normal;
    if (t1.norm() < 1e-6) t1 = Eigen::Vector3d::UnitY() - s.normal.y() * s.normal;
    t1.normalize();
    store3(contacts.tangent1, i, t1);
    store3(contacts.tangent2, i, s.normal.cross(t1));
    contacts.depth_m(i) = s.depth_m;
    contacts.impulse_limit_Ns(i) = s.limit_Ns;
    contacts.patch_id(i) = -1;
    contacts.feature_id(i) = s.feature;
    contacts.pair_kind(i) = static_cast<std::uint8_t>(s.kind);
    contacts.position_correction(i) = s.position_correction;
    const auto it = previous.find({s.a, s.b, s.feature});
    const Eigen::Vector3d p = it == previous.end() ? Eigen::Vector3d::Zero() : it->second;
    contacts.impulse_normal_Ns(i) = p.x();
    contacts.impulse_tangent1_Ns(i) = p.y();
    contacts.impulse_tangent2_Ns(i) = p.z();
  }
}

// Contacts of the bottom corners of box floe `upper` with a plane (point, unit normal) of body `lower`.
inline void addCornerContacts(const World& w, std::int64_t upper, BodyHandle lower, const Eigen::Vector3d& plane_point,
                              const Eigen::Vector3d& plane_normal, std::vector<ContactSpec>& out,
                              ContactPair kind = ContactPair::IceBoundary) {
  const FloeBuffers& f = w.floes;
  const Eigen::Quaterniond q = loadQuat(f.orientation, upper);
  const Eigen::Vector3d x = load3(f.position_m, upper);
  for (std::uint32_t k = 0; k < f.vertexCount(upper); ++k) {
    const Eigen::Vector2d v = f.vertexBody(upper, k);
    const Eigen::Vector3d corner = x + q * Eigen::Vector3d(v.x(), v.y(), -0.5 * f.thickness_m(upper));
    ContactSpec s;
    s.a = lower;
    s.b = floeHandle(upper);
    s.normal = plane_normal;
    s.depth_m = (plane_point - corner).dot(plane_normal);
    s.point_b_m = corner;
    s.point_a_m = corner + s.depth_m * plane_normal;
    s.feature = k;
    s.kind = kind;
    out.push_back(s);
  }
}

// The top face of box floe i as a plane (point, normal).
inline void topPlane(const World& w, std::int64_t i, Eigen::Vector3d& point, Eigen::Vector3d& normal) {
  const Eigen::Quaterniond q = loadQuat(w.floes.orientation, i);
  normal = q * Eigen::Vector3d::UnitZ();
  point = load3(w.floes.position_m, i) + 0.5 * w.floes.thickness_m(i) * normal;
}

inline Eigen::Quaterniond rotated(const Eigen::Quaterniond& q, const Eigen::Vector3d& w, double dt) {
  const double a = w.norm() * dt;
  return a > 0 ? (Eigen::Quaterniond(Eigen::AngleAxisd(a, w.normalized())) * q).normalized() : q;
}

// The pipeline's convention (kernels/dynamics/external_loads.hpp, kernels/dynamics/integrate.hpp): loads accumulate in
// force_N / torque_Nm, gravity included, then v += dt f / m. `extra` loads are kept from the caller.
inline void applyGravityAndLoads(World& w, double dt) {
  FloeBuffers& f = w.floes;
  for (std::int64_t i = 0; i < f.size(); ++i) {
    if (f.inv_mass_perkg(i) <= 0) continue;
    store3(f.force_N, i, w.env.gravity_mps2 / f.inv_mass_perkg(i));
    store3(f.velocity_mps, i, load3(f.velocity_mps, i) + dt * f.inv_mass_perkg(i) * load3(f.force_N, i));
  }
  for (RigidBody& b : w.bodies) {
    if (!b.isDynamic()) continue;
    const Eigen::Vector3d force = b.force_N + b.mass_kg * w.env.gravity_mps2;
    b.velocity_mps += dt * b.inv_mass_perkg * force;
    b.angular_velocity_radps += dt * (b.invInertiaWorld() * b.torque_Nm);
  }
}

// x += dt v, q <- rot(w dt) q for dynamic and kinematic bodies.
inline void integratePositions(World& w, double dt) {
  FloeBuffers& f = w.floes;
  for (std::int64_t i = 0; i < f.size(); ++i) {
    if (f.inv_mass_perkg(i) <= 0) continue;
    store3(f.position_m, i, load3(f.position_m, i) + dt * load3(f.velocity_mps, i));
    storeQuat(f.orientation, i, rotated(loadQuat(f.orientation, i), load3(f.angular_velocity_radps, i), dt));
  }
  for (RigidBody& b : w.bodies) {
    if (b.motion == MotionType::Static) continue;
    b.position_m += dt * b.velocity_mps;
    b.orientation = rotated(b.orientation, b.angular_velocity_radps, dt);
  }
}

// A 2 m x 2 m x 0.5 m box resting on the ground, gravity g tilted by theta towards azimuth phi, friction
// mu_s / mu_k with the ground; runs `duration_s` with `settings`. Result: the box's displacement and velocity.
struct InclineResult {
  Eigen::Vector3d displacement_m;
  Eigen::Vector3d velocity_mps;
};
inline InclineResult runIncline(double theta, double phi, double duration_s, double mu_s, double mu_k,
                                const SolverSettings& settings, double dt = 0.01, double g = 9.81) {
  World w = makeGroundWorld(g * Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                               -std::cos(theta)));
  w.contact[static_cast<int>(ContactPair::IceBoundary)] = ContactProperties{mu_s, mu_k, 0.0};
  const std::int64_t box = addBoxFloe(w, {0, 0, 0.25}, 2.0, 2.0, 0.5);
  const Eigen::Vector3d x0 = load3(w.floes.position_m, box);
  ContactBuffers contacts;
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  const auto steps = static_cast<int>(std::lround(duration_s / dt));
  for (int s = 0; s < steps; ++s) {
    applyGravityAndLoads(w, dt);
    std::vector<ContactSpec> specs;
    addCornerContacts(w, box, rigidHandle(0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), specs);
    setContacts(contacts, specs);
    solver.solveVelocities(w, contacts, joints, settings, dt);
    integratePositions(w, dt);
    solver.correctPositions(w, contacts, settings, dt);
  }
  return {load3(w.floes.position_m, box) - x0, load3(w.floes.velocity_mps, box)};
}

// FNV-1a over the bits of the floe and rigid body state (and the contact impulses).
inline std::uint64_t stateHash(const World& w, const ContactBuffers& c) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    for (int k = 0; k < 8; ++k) {
      h ^= (u >> (8 * k)) & 0xFF;
      h *= 1099511628211ull;
    }
  };
  const FloeBuffers& f = w.floes;
  for (std::int64_t i = 0; i < f.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      mix(f.position_m(i, k));
      mix(f.velocity_mps(i, k));
      mix(f.angular_velocity_radps(i, k));
    }
  for (const RigidBody& b : w.bodies) {
    for (int k = 0; k < 3; ++k) mix(b.position_m[k]), mix(b.velocity_mps[k]), mix(b.angular_velocity_radps[k]);
  }
  for (std::int64_t i = 0; i < c.size(); ++i) mix(c.impulse_normal_Ns(i)), mix(c.impulse_tangent1_Ns(i));
  return h;
}

}  // namespace icetank::test

#include "scenarios/bench/bench_scenes.hpp"
#include "solver/detail/neighbour_contacts.hpp"

namespace icetank::test {

// A broken-ice field (scenarios/bench/bench_scenes.hpp) drifting at 0.2 m/s onto a DYNAMIC box vessel that moves
// into it at 1 m/s; contacts from overlapping bounding circles (solver/detail/neighbour_contacts.hpp).
inline World makeFieldScene(std::int64_t floes, std::uint64_t seed) {
  World w = makeBenchmarkField(floes, 0.75, 2, 6, 1.0, seed);
  const std::size_t v = addBoxVessel(w, 1.0, 30.0);
  RigidBody& vessel = w.bodies[v];
  vessel.motion = MotionType::Dynamic;
  vessel.setMass(vessel.mass_kg, vessel.inertia_body_kgm2);
  for (std::int64_t i = 0; i < w.floes.size(); ++i) w.floes.velocity_mps(i, 0) = -0.2;
  return w;
}

}  // namespace icetank::test
