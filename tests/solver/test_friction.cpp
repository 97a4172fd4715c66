// Coulomb friction of the contact solver: a box on an incline (gravity tilted instead of the plane) sticks
// below tan(theta) = mu_s and slides with a = g (sin(theta) - mu_k cos(theta)) above it, the same in every
// direction for the isotropic disk; the paper's pyramid is anisotropic (Metrikin Sec. 7).
#include "solver_test_scene.hpp"
#include "kernels/math/constants.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace icetank;
using namespace icetank::test;

namespace {

constexpr double kG = 9.81, kMuS = 0.5, kMuK = 0.3, kDt = 0.01;

// The friction suite's incline: mu_s 0.5, mu_k 0.3, the default solver settings with the given friction model.
InclineResult runIncline(double theta, double phi, double duration_s, SimulationSettings::Friction friction) {
  SolverSettings settings;
  settings.friction = friction;
  return icetank::test::runIncline(theta, phi, duration_s, kMuS, kMuK, settings, kDt, kG);
}

}  // namespace

TEST_CASE("a box on an incline below tan(theta) = mu_s sticks in every direction", "[solver][friction]") {
  const double theta = std::atan(0.45);   // above mu_k = 0.3: only static friction holds it
  for (int k = 0; k < 8; ++k) {
    const double phi = k * kPi / 4;
    const InclineResult r = runIncline(theta, phi, 2.0, SimulationSettings::Friction::Isotropic);
    INFO("direction " << k);
    CHECK(r.displacement_m.head<2>().norm() < 1e-4);
    CHECK(r.velocity_mps.head<2>().norm() < 1e-4);
  }
}

TEST_CASE("a box on an incline above tan(theta) = mu_s slides with g (sin - mu_k cos), isotropic within 1 %",
          "[solver][friction]") {
  const double theta = std::atan(0.7);
  const double a = kG * (std::sin(theta) - kMuK * std::cos(theta));
  const double t = 1.0;
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k < 8; ++k) {
    const double phi = k * kPi / 4 + 0.1;   // off the tangent axes too
    const InclineResult r = runIncline(theta, phi, t, SimulationSettings::Friction::Isotropic);
    const Eigen::Vector2d dir(std::cos(phi), std::sin(phi));
    const double v = r.velocity_mps.head<2>().dot(dir);
    INFO("direction " << k << " v " << v << " expected " << a * t);
    CHECK(v == Approx(a * t).epsilon(0.01));
    // Slides straight down the slope.
    CHECK(std::abs(r.velocity_mps.x() * dir.y() - r.velocity_mps.y() * dir.x()) < 1e-3 * a * t);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  CHECK((hi - lo) / (a * t) < 0.01);
}

TEST_CASE("the pyramid friction option is anisotropic: a diagonal slide meets sqrt(2) times the friction",
          "[solver][friction]") {
  const double theta = std::atan(0.9);
  const double t = 1.0;
  const InclineResult along = runIncline(theta, 0.0, t, SimulationSettings::Friction::Pyramid);
  const InclineResult diagonal = runIncline(theta, kPi / 4, t, SimulationSettings::Friction::Pyramid);
  const double a_axis = kG * (std::sin(theta) - kMuK * std::cos(theta));
  const double a_diag = kG * (std::sin(theta) - std::sqrt(2.0) * kMuK * std::cos(theta));
  CHECK(along.velocity_mps.x() == Approx(a_axis * t).epsilon(0.01));
  CHECK(diagonal.velocity_mps.head<2>().norm() == Approx(a_diag * t).epsilon(0.01));
  CHECK(along.velocity_mps.x() > 1.2 * diagonal.velocity_mps.head<2>().norm());
}
