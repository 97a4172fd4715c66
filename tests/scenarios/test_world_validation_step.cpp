// The World validation pass inside the step (issue 19): in validation builds (Debug, ICETANK_VALIDATE=ON,
// the sanitizer job) Simulation::step() checks the World after every stage and stops at the first broken
// invariant, naming the stage; in Release it does not run. The built-in scenarios themselves pass it: in a
// validation build after every stage of every step run here, in any build at the end of the run.
#include <catch2/catch.hpp>

#include "kernels/assert.hpp"
#include "kernels/world/world_validation.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/step/simulation.hpp"
#include "tests/scenarios/no_output.hpp"

#include <limits>

using namespace icetank;
using Catch::Matchers::Contains;

namespace {
// The sanitizer build cannot run CGAL's regular Booleans (a UBSan vptr report inside CGAL 5.5,
// docs/fuzzing.md), which bending calls: there the scenarios run with fracture off (crushing stays on).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kCgalBooleansRun = false;
#else
constexpr bool kCgalBooleansRun = true;
#endif
#elif defined(__SANITIZE_ADDRESS__)
constexpr bool kCgalBooleansRun = false;
#else
constexpr bool kCgalBooleansRun = true;
#endif
}  // namespace

TEST_CASE("the built-in scenarios pass the World validation pass", "[scenarios][validation]") {
  // Managed ice (towing), DP in a turning current, a moored cone, and level ice; with fracture (new floes,
  // convex decomposition, level-ice pieces) where CGAL's Booleans can run.
  for (const char* name : {"default", "dp_fullscale", "moored_cone", "level_icebreaker"}) {
    INFO(name);
    Scenario sc = loadScenario(name);
    if (!kCgalBooleansRun) sc.scene.ice.breakable = false;
    Simulation sim(sc, test::noOutput(20));
    REQUIRE_NOTHROW(sim.run());   // validated after each stage where kValidationBuild
    CHECK_NOTHROW(validateWorld(sim.world(), "the last step"));
  }
}

TEST_CASE("a step from a broken World stops after the first stage in a validation build", "[scenarios][validation]") {
  Simulation sim(loadScenario("default"), test::noOutput(5));
  REQUIRE(sim.world().floes.size() >= 2);
  sim.world().floes.id(1) = sim.world().floes.id(0);   // a duplicate id: changes no dynamics
  if constexpr (kValidationBuild) {
    CHECK_THROWS_WITH(sim.step(), Contains("after stage 'external_loads'") && Contains("not unique"));
  } else {
    CHECK_NOTHROW(sim.step());   // Release: no pass, no cost
  }
}

TEST_CASE("a NaN velocity is caught after the stage that follows it in a validation build", "[scenarios][validation]") {
  if constexpr (!kValidationBuild) return;   // Release: the divergence guard would report it at the step's end
  Simulation sim(loadScenario("default"), test::noOutput(5));
  sim.world().floes.velocity_mps(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(sim.step(), Contains("after stage 'external_loads'") && Contains("velocity_mps is not finite"));
}
