// Field statistics, the SVG top view and the floe-file round trip of generated fields.
#include <catch2/catch.hpp>

#include "io/floe_file.hpp"
#include "kernels/types/input_error.hpp"
#include "scenarios/icefield/ice_field.hpp"
#include "scenarios/icefield/spatial_order.hpp"
#include "kernels/geometry/polygon.hpp"
#include "test_icefield_oracles.hpp"

#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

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
  // One file per process: CTest runs the suite at 1 and 2 threads side by side (and other checkouts may too).
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("icetank_icefield_roundtrip_" + std::to_string(::getpid()) + ".txt")).string();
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

TEST_CASE("generated fields are stored in Z order of their centres, as a permutation of the generator's floes",
          "[scenarios][icefield]") {
  // Oracle: the Morton codes recomputed from the stored floes are non-decreasing, and the sorting only
  // permutes (same count, same total area as the unsorted generator output).
  std::vector<FloeSpec> floes;
  for (int k = 0; k < 500; ++k) {   // scattered order: a multiplicative hash of the grid index
    const int cell = (k * 7919) % 500;
    const double x = 3.0 * (cell % 25), y = 3.0 * (cell / 25);
    FloeSpec f;
    f.outline_world_m = {{x, y}, {x + 2, y}, {x + 2, y + 1 + 0.001 * k}, {x, y + 1}};
    floes.push_back(f);
  }
  double area_before = 0;
  for (const FloeSpec& f : floes) area_before += signedArea(f.outline_world_m);
  std::vector<Eigen::Vector2d> sizes(floes.size());
  for (std::size_t k = 0; k < sizes.size(); ++k) sizes[k] = Eigen::Vector2d(static_cast<double>(k), 0);
  const std::vector<FloeSpec> original = floes;
  icefield::sortSpatially(floes, sizes);
  REQUIRE(floes.size() == 500);
  double area_after = 0;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  std::vector<Eigen::Vector2d> centres;
  for (const FloeSpec& f : floes) {
    area_after += signedArea(f.outline_world_m);
    Eigen::Vector2d a = f.outline_world_m[0], b = a;
    for (const auto& v : f.outline_world_m) {
      a = a.cwiseMin(v);
      b = b.cwiseMax(v);
    }
    centres.push_back(0.5 * (a + b));
    lo = lo.cwiseMin(centres.back());
    hi = hi.cwiseMax(centres.back());
  }
  CHECK(area_after == Approx(area_before).epsilon(1e-14));
  for (std::size_t k = 1; k < centres.size(); ++k)
    CHECK(icefield::mortonCode2d(centres[k - 1].x(), centres[k - 1].y(), lo, hi) <=
          icefield::mortonCode2d(centres[k].x(), centres[k].y(), lo, hi));
  // The per-floe column moved with its floe.
  for (std::size_t k = 0; k < floes.size(); ++k)
    CHECK(floes[k].outline_world_m == original[static_cast<std::size_t>(sizes[k].x())].outline_world_m);
  // Neighbours in memory are neighbours in space: consecutive centres are close on average (a 25 x 20 grid
  // of 3 m cells; the scattered input averaged tens of metres).
  double step_sum = 0;
  for (std::size_t k = 1; k < centres.size(); ++k) step_sum += (centres[k] - centres[k - 1]).norm();
  CHECK(step_sum / 499.0 < 6.0);
}
