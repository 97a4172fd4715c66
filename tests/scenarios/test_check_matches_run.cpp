// `icetank check` refuses whatever `run` refuses before its first step (issue 15, item 7): both go through
// the one set-up pass, buildWorld. Each mutation below passed `check` before and was refused by `run` (or
// ran for ever, or ran on wrong values); now both refuse it with the same message naming the element.
#include <catch2/catch.hpp>

#include "kernels/types/input_error.hpp"
#include "io/scenario_reader.hpp"
#include "scenarios/scene/scene_builder.hpp"
#include "scenarios/step/simulation.hpp"

#include <string>
#include <utility>
#include <vector>

using namespace icetank;
using Catch::Matchers::Contains;

namespace {

const char* kBase = R"(<scenario>
  <simulation><time_step_s>0.01</time_step_s><duration_s>0.02</duration_s></simulation>
  <scene>
    <vessel>
      <builtin_hull type="box" length_m="2" beam_m="1" draft_m="0.2" depth_m="0.5"/>
      <initial_position_m x="4" y="0" z="0"/>
    </vessel>
    <tank><length_m>40</length_m><width_m>10</width_m><depth_m>2.5</depth_m></tank>
    <ice><density_kgpm3>900</density_kgpm3><thickness_m>0.05</thickness_m></ice>
    <fluid><density_kgpm3>1000</density_kgpm3></fluid>
    <ice_field kind="random">
      <x_min_m>10</x_min_m><x_max_m>20</x_max_m><y_min_m>-4</y_min_m><y_max_m>4</y_max_m>
      <concentration>0.2</concentration><d_min_m>0.5</d_min_m><d_max_m>1</d_max_m>
    </ice_field>
  </scene>
</scenario>)";

// The message `check` gives: read, then the set-up pass (apps/cmd_check.cpp does exactly this).
std::string checkError(const std::vector<ScenarioOverride>& o) {
  try {
    const Scenario sc = readScenarioText(kBase, "base.xml", ".", o);
    SceneInfo info;
    (void)buildWorld(sc, info);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The message `run` gives before its first step.
std::string runError(const std::vector<ScenarioOverride>& o) {
  try {
    const Scenario sc = readScenarioText(kBase, "base.xml", ".", o);
    SimulationOptions options;
    options.write_output = false;
    Simulation sim(sc, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("the unmutated base scenario passes check and sets up a run", "[scenarios][check]") {
  CHECK(checkError({}).empty());
  CHECK(runError({}).empty());
}

TEST_CASE("check and run refuse the same mutated inputs with the same message", "[scenarios][check]") {
  const std::vector<std::pair<ScenarioOverride, std::string>> cases = {
      {{"scene/ice/density_kgpm3", "1e308"}, "/scenario/scene/ice/density_kgpm3"},
      {{"scene/ice/density_kgpm3", "1000"}, "/scenario/scene/ice/density_kgpm3"},
      {{"scene/ice/thickness_m", "1e308"}, "/scenario/scene/ice/thickness_m"},
      {{"scene/ice_field/d_min_m", "4.9e-324"}, "/scenario/scene/ice_field/d_min_m"},
      {{"scene/ice_field/d_min_m", "1e-6"}, "/scenario/scene/ice_field/d_min_m"},
      {{"scene/vessel/initial_position_m@z", "1e308"}, "/scenario/scene/vessel/initial_position_m"},
      {{"scene/vessel/scale", "1e308"}, "/scenario/scene/vessel"},
      {{"scene/ice_field/n_ver", "1000000"}, "/scenario/scene/ice_field/n_ver"},
      {{"scene/ice_field/n_fails", "1000000000"}, "/scenario/scene/ice_field/n_fails"},
      {{"scene/ice_field/n_expand", "1000000000"}, "/scenario/scene/ice_field/n_expand"},
      {{"scene/ice_field/n_trials", "1000000000"}, "/scenario/scene/ice_field/n_trials"},
      {{"scene/ice_field/n_size", "1000000000"}, "/scenario/scene/ice_field/n_size"},
  };
  for (const auto& [o, element] : cases) {
    INFO(o.first << " = " << o.second);
    const std::string check = checkError({o});
    CHECK_THAT(check, Contains("base.xml") && Contains(element));
    CHECK(runError({o}) == check);
  }
}
