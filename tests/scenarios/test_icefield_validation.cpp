// Bad ice field input gives an InputError that names the element and what is expected, never a crash.
#include <catch2/catch.hpp>

#include "kernels/types/input_error.hpp"
#include "scenarios/icefield/ice_field.hpp"

#include <functional>
#include <string>

using namespace icetank;

namespace {
IceFieldSpec valid() {
  IceFieldSpec s;
  s.kind = IceFieldSpec::Kind::Random;
  s.x_min_m = 10; s.x_max_m = 20; s.y_min_m = -3; s.y_max_m = 3;
  return s;
}
// Expects an InputError whose element is `element` and whose message contains `words`.
void expectError(const std::function<void(IceFieldSpec&, IceProperties&)>& spoil, const std::string& element,
                 const std::string& words) {
  IceFieldSpec s = valid();
  IceProperties ice;
  spoil(s, ice);
  try {
    validateIceField(s, ice, FluidProperties{}, TankSpec{}, "case.xml");
    FAIL("no InputError for " << element);
  } catch (const InputError& e) {
    CHECK(e.element() == element);
    CHECK(e.file() == "case.xml");
    CHECK_THAT(e.what(), Catch::Contains(words));
  }
}
const std::string F = "/scenario/scene/ice_field/";
}  // namespace

TEST_CASE("a valid spec passes and every kind of bad field parameter names its element", "[scenarios][icefield]") {
  CHECK_NOTHROW(validateIceField(valid(), IceProperties{}, FluidProperties{}, TankSpec{}));
  expectError([](IceFieldSpec& s, IceProperties&) { s.d_min_m = 0.6; s.d_max_m = 0.5; }, F + "d_min_m", "must not exceed d_max_m");
  expectError([](IceFieldSpec& s, IceProperties&) { s.d_min_m = 0; }, F + "d_min_m", "at least 0.001");
  expectError([](IceFieldSpec& s, IceProperties&) { s.concentration = 0; }, F + "concentration", "(0, 1]");
  expectError([](IceFieldSpec& s, IceProperties&) { s.concentration = 1.2; }, F + "concentration", "(0, 1]");
  expectError([](IceFieldSpec& s, IceProperties&) { s.x_max_m = 120; }, F + "x_max_m", "inside the tank");
  expectError([](IceFieldSpec& s, IceProperties&) { s.x_min_m = -1; }, F + "x_min_m", "inside the tank");
  expectError([](IceFieldSpec& s, IceProperties&) { s.y_min_m = -11; }, F + "y_min_m", "inside the tank");
  expectError([](IceFieldSpec& s, IceProperties&) { s.x_max_m = 5; }, F + "x_max_m", "greater than x_min_m");
  expectError([](IceFieldSpec& s, IceProperties&) { s.n_ver = 2; }, F + "n_ver", "[3, 64]");
  expectError([](IceFieldSpec& s, IceProperties&) { s.n_ver = 100; }, F + "n_ver", "[3, 64]");
  expectError([](IceFieldSpec& s, IceProperties&) { s.t_m = 0.5; }, F + "t_m", "[0, 0.5)");
  expectError([](IceFieldSpec& s, IceProperties&) { s.d_lim = 0.5; }, F + "d_lim", ">= 1");
  expectError([](IceFieldSpec& s, IceProperties&) { s.n_fails = 0; }, F + "n_fails", "[1, 1000000]");
  expectError([](IceFieldSpec& s, IceProperties&) { s.n_size = 0; }, F + "n_size", "[1, 1000]");
  expectError([](IceFieldSpec& s, IceProperties&) { s.kind = IceFieldSpec::Kind::Grid; s.grid_jitter = 2; }, F + "grid_jitter", "[0, 0.5)");
  expectError([](IceFieldSpec& s, IceProperties&) {
    s.x_min_m = 0; s.x_max_m = 100; s.y_min_m = -10; s.y_max_m = 10; s.d_min_m = 0.002; }, F + "d_min_m", "check the units");
  expectError([](IceFieldSpec& s, IceProperties&) {
    s.kind = IceFieldSpec::Kind::Dense; s.size_law = IceFieldSpec::SizeLaw::LogNormal; s.size_median_m = 0; },
    F + "size_median_m", "lognormal");
  expectError([](IceFieldSpec& s, IceProperties&) { s.kind = IceFieldSpec::Kind::File; }, F + "floe_file", "path");
}

TEST_CASE("bad ice properties name their element under /scenario/scene/ice", "[scenarios][icefield]") {
  const std::string I = "/scenario/scene/ice/";
  expectError([](IceFieldSpec&, IceProperties& i) { i.density_kgpm3 = 1100; }, I + "density_kgpm3", "float");
  expectError([](IceFieldSpec&, IceProperties& i) { i.thickness_m.value = -1; }, I + "thickness_m", "positive");
  expectError([](IceFieldSpec&, IceProperties& i) { i.flexural_strength_Pa.spread = -2; }, I + "flexural_strength_Pa", ">= 0");
  expectError([](IceFieldSpec&, IceProperties& i) { i.compressive_strength_Pa.min = 5; i.compressive_strength_Pa.max = 1; },
              I + "compressive_strength_Pa", "min");
}

TEST_CASE("generateIceField validates before it generates and an empty kind makes no ice", "[scenarios][icefield]") {
  IceFieldSpec s = valid();
  s.d_min_m = 2;
  CHECK_THROWS_AS(generateIceField(s, IceProperties{}, FluidProperties{}, TankSpec{}), InputError);
  s.kind = IceFieldSpec::Kind::None;   // nothing is checked or made for "none"
  const IceFieldResult r = generateIceField(s, IceProperties{}, FluidProperties{}, TankSpec{});
  CHECK(r.floes.empty());
  CHECK(r.level_ice.empty());
}

TEST_CASE("generator counts of 1e9 are refused with their bound, so a generation always ends", "[scenarios][icefield]") {
  expectError([](IceFieldSpec& s, IceProperties&) { s.n_fails = 1000000000; }, F + "n_fails", "[1, 1000000]");
  expectError([](IceFieldSpec& s, IceProperties&) { s.n_size = 1000000000; }, F + "n_size", "[1, 1000]");
  expectError([](IceFieldSpec& s, IceProperties&) { s.n_expand = 1000000000; }, F + "n_expand", "[0, 64]");
  expectError([](IceFieldSpec& s, IceProperties&) { s.n_trials = 1000000000; }, F + "n_trials", "[0, 10000]");
  // Each count within its bound, the product of the work beyond kMaxPlacementWork.
  expectError([](IceFieldSpec& s, IceProperties&) { s.n_fails = 1000000; s.n_trials = 10000; }, F + "n_fails",
              "candidate expansions");
  expectError([](IceFieldSpec& s, IceProperties&) {
    s.kind = IceFieldSpec::Kind::SizeDistributed; s.n_fails = 2000000; }, F + "n_fails", "[1, 1000000]");
}

TEST_CASE("ice thicker than the tank is deep, or as dense as the water, is refused", "[scenarios][icefield]") {
  const std::string I = "/scenario/scene/ice/";
  expectError([](IceFieldSpec&, IceProperties& i) { i.thickness_m.value = 1e308; }, I + "thickness_m", "tank depth");
  expectError([](IceFieldSpec&, IceProperties& i) { i.density_kgpm3 = 1e308; }, I + "density_kgpm3", "float");
  expectError([](IceFieldSpec&, IceProperties& i) { i.density_kgpm3 = 1025; }, I + "density_kgpm3", "float");
}
