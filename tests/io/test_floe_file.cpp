// Floe files: parsing, defaults, convex pieces, the write/read round trip and every malformed line.
#include <catch2/catch.hpp>

#include "io/floe_file.hpp"
#include "kernels/types/input_error.hpp"
#include "kernels/geometry/polygon.hpp"

#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace icetank;

namespace {
// The message of the InputError that reading `text` throws ("" when none is thrown).
std::string floeError(const std::string& text) {
  try {
    readFloeText(text, "field.floes", FloeFileDefaults{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a square floe line gives its outline, the default thickness and the floating equilibrium height",
          "[io][floe_file]") {
  FloeFileDefaults d;
  d.thickness_m = 0.8;
  const auto floes = readFloeText("# a comment\n\n0 0  2 0  2 1  0 1   # trailing comment\n", "f", d);
  REQUIRE(floes.size() == 1);
  const FloeSpec& f = floes[0];
  REQUIRE(f.outline_world_m.size() == 4);
  CHECK(signedArea(f.outline_world_m) == Approx(2.0).epsilon(1e-15));
  CHECK(f.thickness_m == 0.8);
  CHECK(f.density_kgpm3 == 900.0);
  CHECK(f.sigma_f_Pa == 5e5);
  CHECK(f.sigma_c_Pa == 2e6);
  // Archimedes: draft h rho_i / rho_w, so the prism centre sits at h (1/2 - rho_i / rho_w).
  CHECK(f.center_z_m == Approx(0.8 * (0.5 - 900.0 / 1025.0)).epsilon(1e-15));
  CHECK(f.convex_pieces_world_m.empty());
  CHECK(f.velocity_mps.isZero());
}

TEST_CASE("keywords after the outline override the defaults", "[io][floe_file]") {
  const auto floes = readFloeText(
      "0 0 1 0 1 1 thickness_m 0.5 velocity_mps 0.1 -0.2 angular_velocity_radps 0.3 density_kgpm3 910 "
      "sigma_f_Pa 4e5 sigma_c_Pa +1.5e6 center_z_m -0.1\n",
      "f", FloeFileDefaults{});
  REQUIRE(floes.size() == 1);
  const FloeSpec& f = floes[0];
  CHECK(f.thickness_m == 0.5);
  CHECK(f.velocity_mps == Eigen::Vector3d(0.1, -0.2, 0));
  CHECK(f.angular_velocity_radps == Eigen::Vector3d(0, 0, 0.3));
  CHECK(f.density_kgpm3 == 910);
  CHECK(f.sigma_f_Pa == 4e5);
  CHECK(f.sigma_c_Pa == 1.5e6);
  CHECK(f.center_z_m == -0.1);
}

TEST_CASE("a clockwise outline is stored counter-clockwise with the same vertices", "[io][floe_file]") {
  const auto floes = readFloeText("0 0  0 1  1 1  1 0\n", "f", FloeFileDefaults{});
  REQUIRE(floes.size() == 1);
  CHECK(isCounterClockwise(floes[0].outline_world_m));
  CHECK(signedArea(floes[0].outline_world_m) == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("a concave floe is split into convex pieces that tile its outline", "[io][floe_file]") {
  // An L of area 3 (three unit squares).
  const auto floes = readFloeText("0 0 2 0 2 1 1 1 1 2 0 2\n", "f", FloeFileDefaults{});
  REQUIRE(floes.size() == 1);
  const auto& pieces = floes[0].convex_pieces_world_m;
  REQUIRE(pieces.size() >= 2);
  double sum = 0;
  for (const auto& p : pieces) {
    CHECK(isConvex(p));
    CHECK(isCounterClockwise(p));
    sum += signedArea(p);
  }
  CHECK(sum == Approx(3.0).epsilon(1e-14));   // oracle: the pieces partition the outline
}

TEST_CASE("floes above the breakable area L h^2 are flagged breakable when a ratio is given", "[io][floe_file]") {
  FloeFileDefaults d;
  d.thickness_m = 0.5;
  d.breakable_length_ratio = 20;   // threshold 20 * 0.25 = 5 m^2
  const auto floes = readFloeText("0 0 2 0 2 2 0 2\n0 0 3 0 3 2 0 2\n", "f", d);
  REQUIRE(floes.size() == 2);
  CHECK((floes[0].flags & kFloeBreakable) == 0u);   // 4 m^2
  CHECK((floes[1].flags & kFloeBreakable) != 0u);   // 6 m^2
}

TEST_CASE("writing floes and reading them back gives the same values bit for bit", "[io][floe_file]") {
  std::vector<FloeSpec> floes(2);
  floes[0].outline_world_m = {{0.1, 0.2}, {1.0 / 3.0, 0.25}, {0.3, 0.7}};
  floes[0].thickness_m = 0.123456789012345678;
  floes[0].velocity_mps = {1e-17, -2.5, 0.125};
  floes[0].angular_velocity_radps = {0, 0, 3.14159265358979};
  floes[0].center_z_m = -0.0375;
  floes[1].outline_world_m = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  floes[1].sigma_f_Pa = 7.5e5;
  const std::string path = std::to_string(::getpid()) + "_test_floe_file_roundtrip.floes";   // unique per run
  writeFloeFile(path, floes);
  const auto back = readFloeFile(path, FloeFileDefaults{});
  std::remove(path.c_str());
  REQUIRE(back.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(back[i].outline_world_m == floes[i].outline_world_m);
    CHECK(back[i].thickness_m == floes[i].thickness_m);
    CHECK(back[i].density_kgpm3 == floes[i].density_kgpm3);
    CHECK(back[i].sigma_f_Pa == floes[i].sigma_f_Pa);
    CHECK(back[i].sigma_c_Pa == floes[i].sigma_c_Pa);
    CHECK(back[i].center_z_m == floes[i].center_z_m);
    CHECK(back[i].velocity_mps == floes[i].velocity_mps);
    CHECK(back[i].angular_velocity_radps == floes[i].angular_velocity_radps);
  }
  CHECK(back[1].convex_pieces_world_m.size() >= 2);
}

TEST_CASE("malformed floe lines give an InputError naming the file, the line and what is expected",
          "[io][floe_file][errors]") {
  using Catch::Matchers::Contains;
  CHECK_THAT(floeError("0 0 1 0 1 1\n0 0 1 0 1\n"), Contains("field.floes: line 2") && Contains("odd number"));
  CHECK_THAT(floeError("0 0 1 0 1 x\n"), Contains("line 1") && Contains("'x'"));
  CHECK_THAT(floeError("abc def\n"), Contains("line 1") && Contains("not a number"));
  CHECK_THAT(floeError("0 0 1 0\n"), Contains("line 1") && Contains("at least 3"));
  CHECK_THAT(floeError("0 0 1 0 2 0\n"), Contains("zero area"));
  CHECK_THAT(floeError("0 0 2 2 2 0 0 1\n"), Contains("intersects itself"));   // lopsided bow tie
  CHECK_THAT(floeError("0 0 1 0 1 1 thicknes_m 1\n"), Contains("thicknes_m") && Contains("thickness_m"));
  CHECK_THAT(floeError("0 0 1 0 1 1 thickness_m -1\n"), Contains("thickness_m") && Contains("> 0"));
  CHECK_THAT(floeError("0 0 1 0 1 1 thickness_m\n"), Contains("expected 1"));
  CHECK_THAT(floeError("0 0 1 0 1 1 velocity_mps 1 2 3 4\n"), Contains("expected 2 to 3"));
  CHECK_THAT(floeError("0 0 1 0 1 1 thickness_m 1 thickness_m 2\n"), Contains("twice"));
  CHECK_THAT(floeError("0 0 1 0 1 nan\n"), Contains("'nan'"));
  CHECK_THAT(floeError("# only comments\n\n"), Contains("no floes"));
  CHECK_THAT(floeError(std::string("\x7f\x45\x4c\x46\x02\x01\x00\xff\xfe", 9)), Contains("line 1"));
}

TEST_CASE("a missing floe file gives an InputError naming the path", "[io][floe_file][errors]") {
  try {
    readFloeFile("/nonexistent/dir/field.floes", FloeFileDefaults{});
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains("/nonexistent/dir/field.floes") &&
                                          Catch::Matchers::Contains("cannot open"));
  }
}
