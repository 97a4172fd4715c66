// Fluid loads and time integration together (Sec. 5.3.1 + 5.6): bodies settle at their hydrostatic drafts,
// reach the terminal velocity of the drag law, and are carried by the current, against closed forms.
#include <catch2/catch.hpp>

#include "kernels/dynamics/external_loads.hpp"
#include "kernels/dynamics/integrate.hpp"

#include <cmath>
#include <memory>

using namespace icetank;

namespace {

constexpr double kRhoIce = 900, kRhoWater = 1025;

// One square floe, side a, thickness h, its centre at height z.
World floeWorld(double a, double h, double z) {
  World w;
  w.env.water_density_kgpm3 = kRhoWater;
  FloeSpec s;
  s.outline_world_m = {{0, 0}, {a, 0}, {a, a}, {0, a}};
  s.thickness_m = h;
  s.density_kgpm3 = kRhoIce;
  s.center_z_m = z;
  w.floes.append({s});
  return w;
}

// The loads + integration loop of one step, with an extra constant world force on floe 0.
void step(World& w, double dt, const Eigen::Vector3d& extra_force_N = Eigen::Vector3d::Zero()) {
  clearLoads(w);
  applyGravityAndFluid(w);
  for (int c = 0; c < 3; ++c) w.floes.force_N(0, c) += extra_force_N[c];
  integrateVelocities(w, dt);
  integratePositions(w, dt);
}

// Quadratic-drag coefficient k = 1/2 rho (C_d A_proj + C_s A_sub) of an upright a x a floe moving along x.
double floeDragK(const Environment& env, double a, double draft) {
  const double A_proj = a * draft, A_sub = a * a + 4 * a * draft;
  return 0.5 * env.water_density_kgpm3 * (env.form_drag_coefficient * A_proj + env.skin_drag_coefficient * A_sub);
}

}  // namespace

TEST_CASE("a floe released above its equilibrium settles at the draft h rho_i / rho_w", "[kernels][fluid][integration]") {
  const double h = 0.5, a = 4;
  const double z_eq = floeEquilibriumCenterZ(h, kRhoIce, kRhoWater);
  World w = floeWorld(a, h, z_eq + 0.05);
  // Heave is damped by the form drag of the bottom face alone; quadratic damping lets the amplitude fall only
  // like 1/t, so the drag coefficient is raised to reach a 1e-4 settling within a short test.
  w.env.form_drag_coefficient = 8.5;
  const double dt = 0.02;
  for (int n = 0; n < 150000; ++n) step(w, dt);
  const double draft = 0.5 * h - w.floes.position_m(0, 2), draft_eq = h * kRhoIce / kRhoWater;
  CHECK(draft == Approx(draft_eq).epsilon(1e-4));
  const double omega_heave = std::sqrt(9.81 / draft_eq);   // velocity amplitude = omega * amplitude
  CHECK(std::abs(w.floes.velocity_mps(0, 2)) < omega_heave * 1e-4 * draft_eq);
}

TEST_CASE("a box-shaped vessel released above its equilibrium settles at the draft m / (rho_w L B)",
          "[kernels][fluid][integration]") {
  const double L = 4, B = 2, D = 1, T = 0.6;
  World w;
  w.env.water_density_kgpm3 = kRhoWater;
  w.env.form_drag_coefficient = 8.5;   // as for the floe above
  RigidBody ship;
  ship.motion = MotionType::Dynamic;
  const double m = kRhoWater * L * B * T;
  ship.setMass(m, Eigen::Vector3d(m * (B * B + D * D) / 12, m * (L * L + D * D) / 12, m * (L * L + B * B) / 12));
  ship.fluid_mesh = std::make_shared<TriangleMesh>(makeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(L / 2, B / 2, D / 2)));
  ship.position_m = Eigen::Vector3d(0, 0, D / 2 - T + 0.05);
  w.bodies.push_back(ship);
  w.vessel = 0;
  for (int n = 0; n < 150000; ++n) step(w, 0.02);
  const RigidBody& s = w.bodies[0];
  CHECK(D / 2 - s.position_m.z() == Approx(T).epsilon(1e-4));
  CHECK(s.position_m.head<2>().norm() < 1e-9);
  CHECK(std::abs(s.velocity_mps.z()) < std::sqrt(9.81 / T) * 1e-4 * T);
}

TEST_CASE("a floe pushed by a constant horizontal force follows v = u_t tanh(t / tau) to the terminal velocity",
          "[kernels][fluid][integration]") {
  const double h = 1, a = 10, F = 1000;
  World w = floeWorld(a, h, floeEquilibriumCenterZ(h, kRhoIce, kRhoWater));
  const double draft = h * kRhoIce / kRhoWater, m = kRhoIce * a * a * h;
  const double k = floeDragK(w.env, a, draft);
  const double u_t = std::sqrt(F / k), tau = m / (k * u_t);   // m v' = F - k v^2
  const double dt = 0.01;
  int n = 0;
  for (; n * dt < tau; ++n) step(w, dt, Eigen::Vector3d(F, 0, 0));
  CHECK(w.floes.velocity_mps(0, 0) == Approx(u_t * std::tanh(n * dt / tau)).epsilon(2e-3));
  for (; n * dt < 10 * tau; ++n) step(w, dt, Eigen::Vector3d(F, 0, 0));
  CHECK(w.floes.velocity_mps(0, 0) == Approx(u_t).epsilon(1e-3));
  CHECK(std::abs(w.floes.velocity_mps(0, 1)) < 1e-9);
}

TEST_CASE("a floe at rest in a current is carried towards the current speed as the quadratic law predicts",
          "[kernels][fluid][integration]") {
  const double h = 1, a = 10, u_c = 0.5;
  World w = floeWorld(a, h, floeEquilibriumCenterZ(h, kRhoIce, kRhoWater));
  w.env.current_mps = Eigen::Vector3d(u_c, 0, 0);
  const double draft = h * kRhoIce / kRhoWater, m = kRhoIce * a * a * h;
  const double k = floeDragK(w.env, a, draft);
  // Relative velocity r = v - u_c obeys m r' = -k |r| r: r(t) = r0 / (1 + k |r0| t / m), r0 = -u_c.
  const auto analytic = [&](double t) { return u_c - u_c / (1 + k * u_c * t / m); };
  const double dt = 0.01;
  int n = 0;
  for (const double t_check : {5.0, 30.0, 200.0, 1000.0}) {
    for (; n * dt < t_check; ++n) step(w, dt);
    CHECK(w.floes.velocity_mps(0, 0) == Approx(analytic(n * dt)).epsilon(2e-3));
  }
  CHECK(w.floes.velocity_mps(0, 0) > 0.95 * u_c);
  CHECK(std::abs(w.floes.velocity_mps(0, 1)) < 1e-9);
}

TEST_CASE("a spinning floe's viscous angular drag decays the spin as the exact solution, even where explicit drag "
          "would reverse it", "[kernels][fluid][integration]") {
  // I dw/dt = -c |w| w about the vertical principal axis has w(t) = w0 / (1 + c w0 t / I), and the linearly
  // implicit drag step w -> w / (1 + c |w| dt / I) is exactly that map (kernels/dynamics/fluid_forces.hpp).
  const double a = 0.5, h = 0.1, w0 = 40, dt = 0.02;
  const double z_eq = floeEquilibriumCenterZ(h, kRhoIce, kRhoWater);
  World w = floeWorld(a, h, z_eq);
  w.env.current_mps.setZero();
  w.env.angular_drag_model = AngularDragModel::Viscous;
  w.env.angular_drag_coefficient = 1.0;
  const double draft = h * kRhoIce / kRhoWater;
  const double A_sub = a * a + 4 * a * draft, l = (2 * a + h) / 3;
  const double c = 0.5 * kRhoWater * w.env.angular_drag_coefficient * A_sub * l * l * l;
  const double m = kRhoIce * a * a * h, I_z = m * (a * a + a * a) / 12;
  REQUIRE(c * w0 * dt / I_z > 2);   // explicit drag overshoots: the spin would reverse and grow

  SECTION("implicit: the exact decay") {
    store3(w.floes.angular_velocity_radps, 0, Eigen::Vector3d(0, 0, w0));
    for (int n = 1; n <= 200; ++n) {
      clearLoads(w);
      applyGravityAndFluid(w, dt);
      integrateVelocities(w, dt);
      integratePositions(w, dt);
      const double exact = w0 / (1 + c * w0 * n * dt / I_z);
      REQUIRE(w.floes.angular_velocity_radps(0, 2) == Approx(exact).epsilon(1e-6));
    }
  }
  SECTION("explicit (the paper's): one step reverses the spin") {
    store3(w.floes.angular_velocity_radps, 0, Eigen::Vector3d(0, 0, w0));
    clearLoads(w);
    applyGravityAndFluid(w);
    integrateVelocities(w, dt);
    CHECK(w.floes.angular_velocity_radps(0, 2) < -w0);
  }
}
