// Sweep description and expansion (scenarios/sweep/sweep_description, sweep_plan) and the summary statistics
// (sweep_summary): run order, derived direction values, ranges, seeds, validation, statistics oracles.
#include "kernels/types/input_error.hpp"
#include "scenarios/sweep/sweep_description.hpp"
#include "scenarios/sweep/sweep_plan.hpp"
#include "scenarios/sweep/sweep_summary.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

using namespace icetank;

namespace {

const std::string kDataDir = std::string(ICETANK_SOURCE_DIR) + "/tests/data/sweep";

SweepPlan planOf(const std::string& body) {
  return expandSweep(readSweepText("<sweep><base>tiny_dp.xml</base>" + body + "</sweep>", "test.xml", kDataDir));
}

std::string overrideValue(const SweepRun& run, const std::string& path) {
  for (const auto& o : run.overrides)
    if (o.first == path) return o.second;
  return "<none>";
}

// The element an InputError of `body` names ("" if it does not throw).
std::string errorElement(const std::string& body) {
  try {
    (void)planOf(body);
  } catch (const InputError& e) {
    CHECK(e.file() == "test.xml");
    return e.element();
  }
  return "";
}

}  // namespace

TEST_CASE("A grid sweep expands with the first parameter varying slowest", "[scenarios][sweep]") {
  const SweepPlan plan = planOf(R"(<parameter path="scene/ice/thickness_m"><values>0.1 0.2</values></parameter>
      <parameter path="scene/ice_field/concentration"><values>0.5 0.6 0.7</values></parameter>)");
  REQUIRE(plan.runs.size() == 6);
  const char* thickness[6] = {"0.1", "0.1", "0.1", "0.2", "0.2", "0.2"};
  const char* concentration[6] = {"0.5", "0.6", "0.7", "0.5", "0.6", "0.7"};
  for (int i = 0; i < 6; ++i) {
    CHECK(plan.runs[i].index == i);
    CHECK(overrideValue(plan.runs[i], "scene/ice/thickness_m") == thickness[i]);
    CHECK(overrideValue(plan.runs[i], "scene/ice_field/concentration") == concentration[i]);
    CHECK_FALSE(plan.runs[i].seed_overridden);
  }
}

TEST_CASE("A zip sweep pairs the k-th values of every parameter", "[scenarios][sweep]") {
  const SweepPlan plan = planOf(R"(<combine>zip</combine>
      <parameter path="scene/ice/thickness_m"><values>0.1 0.2 0.3</values></parameter>
      <parameter path="scene/ice_field/concentration"><values>0.5 0.6 0.7</values></parameter>)");
  REQUIRE(plan.runs.size() == 3);
  CHECK(overrideValue(plan.runs[2], "scene/ice/thickness_m") == "0.3");
  CHECK(overrideValue(plan.runs[2], "scene/ice_field/concentration") == "0.7");
}

TEST_CASE("A direction parameter writes speed times cos and sin of the angle into both drift vectors",
          "[scenarios][sweep]") {
  const SweepPlan plan = planOf(R"(<parameter name="v"><values>0.5 2</values></parameter>
      <parameter kind="direction" name="dir" speed="v"><values>90 30</values></parameter>)");
  REQUIRE(plan.runs.size() == 4);
  // 90 degrees: exactly along +y, no 6e-17 in x.
  CHECK(overrideValue(plan.runs[0], "scene/fluid/current_mps@x") == "0");
  CHECK(overrideValue(plan.runs[0], "scene/fluid/current_mps@y") == "0.5");
  CHECK(overrideValue(plan.runs[0], "scene/fluid/ice_initial_velocity_mps@y") == "0.5");
  // 30 degrees at 2 m/s: (sqrt(3), 1).
  double x = 0, y = 0;
  REQUIRE(parseSweepNumber(overrideValue(plan.runs[3], "scene/fluid/ice_initial_velocity_mps@x"), &x));
  REQUIRE(parseSweepNumber(overrideValue(plan.runs[3], "scene/fluid/ice_initial_velocity_mps@y"), &y));
  CHECK(x == Approx(std::sqrt(3.0)).epsilon(1e-15));
  CHECK(y == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("Ranges include their end and are written rounded to 12 significant digits", "[scenarios][sweep]") {
  const SweepPlan plan = planOf(R"(<parameter path="scene/ice_field/concentration"><range from="0.6" to="0.9" step="0.1"/></parameter>)");
  REQUIRE(plan.runs.size() == 4);
  CHECK(overrideValue(plan.runs[3], "scene/ice_field/concentration") == "0.9");
  const SweepPlan down = planOf(R"(<parameter path="scene/ice/thickness_m"><range from="0.3" to="0.1" step="-0.1"/></parameter>)");
  REQUIRE(down.runs.size() == 3);
  CHECK(overrideValue(down.runs[2], "scene/ice/thickness_m") == "0.1");
}

TEST_CASE("Seeds follow the rule: fixed, base plus index, or a distinct mixed seed per run", "[scenarios][sweep]") {
  const std::string p = R"(<parameter path="scene/ice/thickness_m"><values>0.1 0.2 0.3</values></parameter>)";
  const SweepPlan fixed = planOf(p + R"(<seed rule="fixed" base="7"/>)");
  for (const auto& r : fixed.runs) CHECK(overrideValue(r, "simulation/seed") == "7");
  const SweepPlan plus = planOf(p + R"(<seed rule="base_plus_index" base="7" paths="simulation/seed scene/ice_field/seed"/>)");
  CHECK(overrideValue(plus.runs[2], "simulation/seed") == "9");
  CHECK(overrideValue(plus.runs[2], "scene/ice_field/seed") == "9");
  const SweepPlan mixed = planOf(p + R"(<seed rule="per_run" base="7"/>)");
  std::set<std::uint64_t> seeds;
  for (const auto& r : mixed.runs) {
    seeds.insert(r.seed);
    CHECK(r.seed < (std::uint64_t{1} << 53));   // exact as a double in the summary
    CHECK(r.seed == sweepRunSeed(SweepDescription::SeedRule::PerRun, 7, r.index));
  }
  CHECK(seeds.size() == 3);
}

TEST_CASE("Bad sweep descriptions are InputErrors naming the element", "[scenarios][sweep]") {
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m" path="scene/ice/density_kgpm3"><values>0.1</values></parameter>)") ==
        "/sweep/parameter[1]@path");   // a repeated attribute (issue 15)
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><values>0.1</values></parameter><steps>1000000001</steps>)") ==
        "/sweep/steps");   // beyond the step limit of kernels/types/scenario.hpp
  CHECK_THROWS_WITH(readSweepFile(kDataDir), Catch::Matchers::Contains("is a directory; expected a sweep XML file"));
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><range from="0.9" to="0.6" step="0.1"/></parameter>)") ==
        "/sweep/parameter[1]/range@step");
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><range from="0.1" to="0.6" step="0"/></parameter>)") ==
        "/sweep/parameter[1]/range@step");
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><range from="a" to="0.6" step="0.1"/></parameter>)") ==
        "/sweep/parameter[1]/range@from");
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><values> </values></parameter>)") ==
        "/sweep/parameter[1]/values");
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><values>0.1 abc</values></parameter>)") ==
        "/sweep/parameter[1]/values");
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m" unit="m"><values>0.1</values></parameter>)") ==
        "/sweep/parameter[1]@unit");
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><values>0.1</values></parameter><repeat>2</repeat>)") ==
        "/sweep/repeat");
  CHECK(errorElement(R"(<combine>zip</combine><parameter path="scene/ice/thickness_m"><values>0.1 0.2</values></parameter>
      <parameter path="scene/ice_field/concentration"><values>0.5</values></parameter>)") == "/sweep/parameter[2]");
  CHECK(errorElement(R"(<parameter kind="direction" speed="nope"><values>0</values></parameter>)") ==
        "/sweep/parameter[1]@speed");
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><values>0.1</values></parameter><percentile>101</percentile>)") ==
        "/sweep/percentile");
  CHECK_THROWS_AS(readSweepText("<sweep><base>no_such_file.xml</base></sweep>", "test.xml", kDataDir), InputError);
}

TEST_CASE("Validation stops on an unknown path and rejects only the run that gets a negative thickness",
          "[scenarios][sweep]") {
  CHECK_THROWS_AS(validateSweepPlan(planOf(R"(<parameter path="scene/ice/thicknes_m"><values>0.1 0.2</values></parameter>)")),
                  InputError);
  CHECK_THROWS_AS(validateSweepPlan(planOf(R"(<parameter path="scene/ice/thickness_m"><values>thick thin</values></parameter>)")),
                  InputError);
  const std::vector<std::string> rejected =
      validateSweepPlan(planOf(R"(<parameter path="scene/ice/thickness_m"><values>0.05 -0.05 0.06</values></parameter>)"));
  REQUIRE(rejected.size() == 3);
  CHECK(rejected[0].empty());
  CHECK(rejected[1].find("thickness_m") != std::string::npos);
  CHECK(rejected[2].empty());
}

TEST_CASE("The percentile interpolates linearly between order statistics", "[scenarios][sweep]") {
  const std::vector<double> v{5, 1, 4, 2, 3};
  CHECK(sweepPercentile(v, 0) == 1);
  CHECK(sweepPercentile(v, 50) == 3);
  CHECK(sweepPercentile(v, 95) == Approx(4.8).epsilon(1e-15));   // h = 4 * 0.95 = 3.8: 4 + 0.8 * (5 - 4)
  CHECK(sweepPercentile(v, 100) == 5);
  CHECK(std::isnan(sweepPercentile({}, 50)));
}

TEST_CASE("Component statistics are the mean and population deviation of the value and the max of its size",
          "[scenarios][sweep]") {
  const SweepComponentStats s = sweepComponentStats({-3, 1, 2}, 50);
  CHECK(s.mean == 0);
  CHECK(s.std_dev == Approx(std::sqrt(14.0 / 3.0)).epsilon(1e-15));   // (9 + 1 + 4) / 3
  CHECK(s.max_abs == 3);
  CHECK(s.percentile_abs == 2);   // |values| sorted 1 2 3
}

TEST_CASE("DP statistics rotate the thrust into the vessel axes and wrap the heading error", "[scenarios][sweep]") {
  // Heading pi/2 (bow along +y): a world thrust along +y is pure surge. Heading 2 pi - 0.1 is 0.1 rad off.
  const double pi = std::acos(-1.0);
  const std::vector<double> thrust{0, 100, 0, 30, 0, 0};
  const std::vector<double> torque{0, 0, 20, 0, 0, -50};
  const std::vector<double> pos{3, 4, 0, 0, 0, 0};
  const std::vector<double> rpy{0, 0, pi / 2, 0, 0, 2 * pi - 0.1};
  const double setpoint[3] = {0, 0, 0}, limits[3] = {200, 60, 100};
  const SweepDpStats st = sweepDpStats(thrust, torque, pos, rpy, setpoint, limits);
  CHECK(st.thrust_utilisation[0] == Approx(0.5));    // surge 100 / 200
  CHECK(st.thrust_utilisation[1] == Approx(30 * std::sin(0.1) / 60));   // row 2: 30 N along x, 0.1 rad off the bow
  CHECK(st.thrust_utilisation[2] == Approx(0.5));    // |-50| / 100
  CHECK(st.max_position_error_m == Approx(5.0));     // 3-4-5
  CHECK(st.max_heading_error_rad == Approx(pi / 2));
}

TEST_CASE("Sweep numbers use the readers' one strict parser: no hexadecimal, subnormal or partial number",
          "[scenarios][sweep]") {
  double v = 0;
  for (const char* bad : {"0x10", "4.9e-324", "1e-999", "nan", "inf", "1e", "5abc", "1,9", ""}) {
    INFO(bad);
    CHECK_FALSE(parseSweepNumber(bad, &v));
  }
  CHECK(parseSweepNumber(" +0.5 ", &v));
  CHECK(v == 0.5);
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><range from="0x1" to="0.6" step="0.1"/></parameter>)") ==
        "/sweep/parameter[1]/range@from");
  CHECK(errorElement(R"(<parameter path="scene/ice/thickness_m"><values>0.5</values></parameter><steps>0x10</steps>)") ==
        "/sweep/steps");
}

TEST_CASE("Many long ranges are refused before they fill memory", "[scenarios][sweep]") {
  std::string body;
  for (int k = 0; k < 11; ++k)
    body += "<parameter path=\"scene/ice/thickness_m\"><range from=\"0\" to=\"99999\" step=\"1\"/></parameter>";
  CHECK(errorElement(body) == "/sweep/parameter[11]");
}
