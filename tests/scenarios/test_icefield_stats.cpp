// Field statistics, the SVG top view and the floe-file round trip of generated fields.
#include <catch2/catch.hpp>

#include "io/floe_file.hpp"
#include "io/input_error.hpp"
#include "scenarios/icefield/ice_field.hpp"
#include "test_icefield_oracles.hpp"

#include <cstdio>
#include <filesystem>
#include <string>

using namespace icetank;

namespace {
FloeSpec square(double x, double y, double side) {
  FloeSpec f;
  f.outline_world_m = {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
  return f;
}
std::size_t countOf(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t p = text.find(word); p != std::string::npos; p = text.find(word, p + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("statistics of three squares give their count, sizes, areas and concentration", "[scenarios][icefield]") {
  const std::vector<FloeSpec> floes{square(0, 0, 1), square(2, 0, 2), square(5, 0, 3)};
  const IceFieldStats s = computeIceFieldStats(floes, {}, 100.0, 0.2);
  CHECK(s.floe_count == 3);
  CHECK(s.ice_area_m2 == Approx(14.0));
  CHECK(s.achieved_concentration == Approx(0.14));
  CHECK_FALSE(s.target_reached);
  CHECK(s.size_min_m == Approx(1.0));
  CHECK(s.size_mean_m == Approx(2.0));
  CHECK(s.size_max_m == Approx(3.0));
  CHECK(s.area_mean_m2 == Approx(14.0 / 3));
  const std::string text = formatIceFieldStats(s);
  CHECK_THAT(text, Catch::Contains("14 %"));
  CHECK_THAT(text, Catch::Contains("NOT reached"));
  CHECK_THAT(text, Catch::Contains("3 floes"));
}

TEST_CASE("the SVG top view draws the tank, the field rectangle and one polygon per floe", "[scenarios][icefield]") {
  IceFieldSpec spec;
  spec.kind = IceFieldSpec::Kind::Grid;
  spec.x_min_m = 1; spec.x_max_m = 9; spec.y_min_m = -2; spec.y_max_m = 2;
  spec.d_min_m = 0.5; spec.d_max_m = 1; spec.concentration = 0.5;
  const TankSpec tank{10, 6, 2, true};
  const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, tank);
  const std::string svg = iceFieldSvg(r, spec, tank);
  CHECK(countOf(svg, "class=\"floe\"") == r.floes.size());
  CHECK(countOf(svg, "class=\"tank\"") == 1);
  CHECK(countOf(svg, "class=\"region\"") == 1);
  CHECK_THAT(svg, Catch::StartsWith("<?xml"));
  CHECK_THROWS_AS(writeIceFieldSvg("/nonexistent-dir/x.svg", r, spec, tank), InputError);
}

TEST_CASE("a generated field written as a floe file reads back as the file field", "[scenarios][icefield]") {
  IceFieldSpec spec;
  spec.kind = IceFieldSpec::Kind::Dense;
  spec.x_min_m = 1; spec.x_max_m = 9; spec.y_min_m = -2; spec.y_max_m = 2;
  spec.d_min_m = 0.3; spec.d_max_m = 1; spec.concentration = 0.9;
  const TankSpec tank{10, 6, 2, true};
  const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, tank);
  const std::string path = (std::filesystem::temp_directory_path() / "icetank_icefield_roundtrip.txt").string();
  writeFloeFile(path, r.floes);
  IceFieldSpec file_spec = spec;   // the concentration is taken over the spec's rectangle
  file_spec.kind = IceFieldSpec::Kind::File;
  file_spec.floe_file_path = path;
  const IceFieldResult back = generateIceField(file_spec, IceProperties{}, FluidProperties{}, tank);
  std::remove(path.c_str());
  REQUIRE(back.floes.size() == r.floes.size());
  CHECK(back.stats.achieved_concentration == Approx(r.stats.achieved_concentration).epsilon(1e-12));
  for (std::size_t i = 0; i < r.floes.size(); ++i) {
    CHECK(test::shoelaceArea(back.floes[i].outline_world_m) == Approx(test::shoelaceArea(r.floes[i].outline_world_m)).epsilon(1e-12));
    CHECK(back.floes[i].thickness_m == r.floes[i].thickness_m);
  }
}
