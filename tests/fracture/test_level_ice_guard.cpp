// Guard of the level-ice validation (docs/validation.md, "Level-ice resistance"): one of its nine cases,
// h = 1.1 m, v = 3 m/s, seed 19 (run 8 of scenarios/sweeps/lindqvist.xml), end to end with the converged
// defaults, over the validation's own steady window (bow 1.0 L .. 1.25 L into the ice). The simulated
// resistance over Lindqvist's must stay in the band of its ensemble, the solver must converge, and the
// hull load split must add up. A model change that moves the level-ice loads fails here first; then re-run
// tools/validate_lindqvist.sh and update the doc and this band together. About 35 s, run once at 2 threads.
#include <catch2/catch.hpp>

#include "fracture/level_ice_resistance.hpp"
#include "level_icebreaker_hull.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/step/simulation.hpp"

#include <cmath>

using namespace icetank;

TEST_CASE("level ice, 1.1 m at 3 m/s: the steady resistance stays in its validated band", "[fracture][lindqvist][guard]") {
  Scenario sc = loadScenario("level_icebreaker");
  sc.scene.ice.thickness_m = Distribution{Distribution::Kind::Constant, 1.1};
  sc.scene.type.towing.speed_mps = 3.0;
  sc.simulation.seed = 19;
  const double v = 3.0, dt = sc.simulation.time_step_s, L = 100.0;
  SimulationOptions o;
  o.write_output = false;
  o.steps = static_cast<std::int64_t>(std::llround(44.0 / dt));   // the sweep's duration for 3 m/s
  Simulation sim(sc, o);
  double x_first_contact = NAN, sum_N = 0, split_error_N = 0;
  std::int64_t n = 0, capped = 0;
  for (std::int64_t k = 0; k < o.steps; ++k) {
    sim.step();
    const StepRecord& r = sim.lastRecord();
    if (std::isnan(x_first_contact) && r.contact_force_N.norm() > 0) x_first_contact = r.position_m.x();
    if (std::isnan(x_first_contact)) continue;
    const double penetration_m = r.position_m.x() - x_first_contact;
    if (penetration_m < 1.0 * L || penetration_m > 1.25 * L) continue;
    sum_N += -r.contact_force_N.x();
    ++n;
    capped += r.solver_converged ? 0 : 1;
    const Eigen::Vector3d partners = r.ice_load_sheet_N + r.ice_load_pieces_N + r.ice_load_submerged_N;
    const Eigen::Vector3d regions = r.ice_load_bow_N + r.ice_load_shoulder_N + r.ice_load_side_N + r.ice_load_bottom_N;
    split_error_N = std::max({split_error_N, (partners - r.contact_force_N).norm(), (regions - r.contact_force_N).norm()});
  }
  REQUIRE(n > 100);
  const double resistance_N = sum_N / static_cast<double>(n);
  LindqvistIce ice;
  ice.thickness_m = 1.1;
  const double lindqvist_N = lindqvistResistance(test::levelIcebreakerHull(), ice, v).total_N;
  const double ratio = resistance_N / lindqvist_N;
  INFO("R_sim " << resistance_N << " N, Lindqvist " << lindqvist_N << " N, ratio " << ratio << ", capped " << capped
                << " of " << n << " steps");
  // The band: this case's three seeds in docs/validation.md (0.586, 0.605, 0.589) with room for the scatter a
  // harmless change of the summation order brings (the runs are chaotic); not the +-20 % target, which the
  // model does not meet yet (docs/validation.md, "Verdict").
  CHECK(ratio > 0.54);
  CHECK(ratio < 0.68);
  CHECK(static_cast<double>(capped) <= 0.01 * static_cast<double>(n));   // converged loads
  CHECK(split_error_N <= 1e-6 * lindqvist_N);
}
