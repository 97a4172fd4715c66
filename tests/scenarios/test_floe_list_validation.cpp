// Floe files get the checks generated fields get (issue 15, item 4): per-floe values in the ranges of <ice>,
// outlines inside the tank, no overlapping floes (checked against a brute-force oracle), and no floe inside
// the vessel's hull at its initial position.
#include <catch2/catch.hpp>

#include "kernels/types/input_error.hpp"
#include "io/scenario_reader.hpp"
#include "scenarios/icefield/floe_list_validation.hpp"
#include "scenarios/scene/scene_builder.hpp"

#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

using namespace icetank;
using Catch::Matchers::Contains;

namespace {

// A scenario (tank 100 x 20 x 5 m, water 1025 kg/m^3) whose ice field is the floe file `floes`; with a
// 10 x 4 m box vessel at (20, 0) when `vessel` is set.
Scenario scenarioWithFloes(const std::string& floes, bool vessel = false) {
  const std::string path = std::to_string(::getpid()) + "_list.floes";
  std::ofstream(path) << floes;
  const std::string v = vessel ? "<vessel><builtin_hull type=\"box\" length_m=\"10\" beam_m=\"4\" draft_m=\"1\" "
                                 "depth_m=\"2\"/><initial_position_m x=\"20\" y=\"0\" z=\"0\"/></vessel>"
                               : "";
  return readScenarioText("<scenario><scene>" + v + "<ice_field kind=\"file\"><floe_file>" + path +
                              "</floe_file></ice_field></scene></scenario>",
                          "s.xml", ".");
}

std::string setUpError(const std::string& floes, bool vessel = false) {
  try {
    SceneInfo info;
    (void)buildWorld(scenarioWithFloes(floes, vessel), info);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string square(double x, double y, double side, const std::string& extra = "") {
  auto n = [](double v) { return std::to_string(v); };
  return n(x) + " " + n(y) + "  " + n(x + side) + " " + n(y) + "  " + n(x + side) + " " + n(y + side) + "  " + n(x) +
         " " + n(y + side) + " " + extra + "\n";
}

}  // namespace

TEST_CASE("a floe denser than the water, or with a thickness or height of 1e308, is refused with its line",
          "[scenarios][floe_list]") {
  CHECK_THAT(setUpError(square(50, 0, 1) + square(60, 0, 1, "density_kgpm3 2000")),
             Contains("line 2") && Contains("density_kgpm3") && Contains("below the water density"));
  CHECK_THAT(setUpError(square(50, 0, 1, "density_kgpm3 1e308")), Contains("line 1") && Contains("density"));
  CHECK_THAT(setUpError(square(50, 0, 1, "thickness_m 1e308")), Contains("line 1") && Contains("thickness_m"));
  CHECK_THAT(setUpError(square(50, 0, 1, "thickness_m 6")), Contains("tank depth"));
  CHECK_THAT(setUpError(square(50, 0, 1, "center_z_m 1e308")), Contains("line 1") && Contains("center_z_m"));
  CHECK_THAT(setUpError(square(50, 0, 1, "center_z_m -1e308")), Contains("line 1") && Contains("center_z_m"));
  CHECK(setUpError(square(50, 0, 1, "density_kgpm3 950 thickness_m 0.5 center_z_m -0.2")).empty());
}

TEST_CASE("a floe outside the tank or bigger than it is refused", "[scenarios][floe_list]") {
  CHECK_THAT(setUpError(square(-5, 0, 1)), Contains("line 1") && Contains("outside the tank"));
  CHECK_THAT(setUpError(square(50, 9.5, 1)), Contains("outside the tank"));
  CHECK_THAT(setUpError("0 -15  120 -15  120 15  0 15\n"), Contains("outside the tank"));
  CHECK(setUpError("0 -10  100 -10  100 10  0 10\n").empty());   // the whole tank, touching the walls, is inside
}

TEST_CASE("overlapping or identical floes are refused, touching ones accepted", "[scenarios][floe_list]") {
  CHECK_THAT(setUpError(square(50, 0, 2) + square(10, 0, 1) + square(51, 1, 2)),
             Contains("line 3") && Contains("overlaps the floe of line 1"));
  CHECK_THAT(setUpError(square(50, 0, 2) + square(50, 0, 2)), Contains("line 2") && Contains("line 1"));
  // A concave L around a square in its notch: the boxes overlap, the floes only touch.
  CHECK(setUpError("60 0  64 0  64 1  61 1  61 4  60 4\n" + square(61, 1, 3) + square(50, 0, 2) + square(52, 0, 2))
            .empty());
  CHECK_THAT(setUpError("60 0  64 0  64 1  61 1  61 4  60 4\n" + square(60.5, 0.5, 1)), Contains("line 2"));
}

TEST_CASE("a floe inside the vessel's hull at its initial position is refused", "[scenarios][floe_list]") {
  CHECK_THAT(setUpError(square(50, 0, 1) + square(19, -0.5, 1), true),
             Contains("line 2") && Contains("vessel's collision hull") && Contains("initial_position_m"));
  CHECK_THAT(setUpError(square(24.5, 1.5, 1), true), Contains("line 1"));   // a corner reaching into the hull
  CHECK(setUpError(square(25.5, 0, 1) + square(50, 0, 1), true).empty());   // clear of the 10 x 4 m box
}

TEST_CASE("the overlap pass agrees with a brute-force pairwise oracle on random floes", "[scenarios][floe_list]") {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> x(0, 95), y(-10, 5), side(0.5, 5);
  TankSpec tank;
  for (int round = 0; round < 40; ++round) {
    std::vector<FloeSpec> floes(30);
    for (auto& f : floes) {
      const double x0 = x(rng), y0 = y(rng), s = side(rng);
      f.outline_world_m = {{x0, y0}, {x0 + s, y0}, {x0 + s, y0 + s}, {x0, y0 + s}};
      f.center_z_m = -0.4;
    }
    bool oracle = false;
    for (std::size_t i = 0; i < floes.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        oracle |= icefield::convexIntersectionArea(floes[i].outline_world_m, floes[j].outline_world_m) > 1e-6;
    bool thrown = false;
    try {
      icefield::validateListedFloes(floes, {"f", {}}, tank, 1025);
    } catch (const InputError&) {
      thrown = true;
    }
    CHECK(thrown == oracle);
  }
}

TEST_CASE("a touching grid of 10^5 floes passes the overlap pass", "[scenarios][floe_list]") {
  std::vector<FloeSpec> floes;
  for (int i = 0; i < 400; ++i)
    for (int j = 0; j < 250; ++j) {
      FloeSpec f;
      const double x0 = 0.25 * i, y0 = -10 + 0.0625 * j;   // exact binary fractions: edges meet exactly
      f.outline_world_m = {{x0, y0}, {x0 + 0.25, y0}, {x0 + 0.25, y0 + 0.0625}, {x0, y0 + 0.0625}};
      f.thickness_m = 0.05;
      floes.push_back(f);
    }
  CHECK_NOTHROW(icefield::validateListedFloes(floes, {"f", {}}, TankSpec{}, 1025));
  floes[54321].outline_world_m[2] += Eigen::Vector2d(0.01, 0.01);   // now reaches into its neighbours
  CHECK_THROWS_WITH(icefield::validateListedFloes(floes, {"f", {}}, TankSpec{}, 1025), Contains("floe 54321"));
}
