// Level ice (Metrikin 2014, Sec. 4.3.1; docs/icefield.md, "Level ice").
#include <catch2/catch.hpp>

#include "scenarios/icefield/ice_field.hpp"
#include "test_icefield_oracles.hpp"

using namespace icetank;

namespace {
IceFieldSpec levelSpec(double slope) {
  IceFieldSpec s;
  s.kind = IceFieldSpec::Kind::Level;
  s.x_min_m = 20; s.x_max_m = 80; s.y_min_m = -10; s.y_max_m = 10;
  s.level_thickness_slope = slope;
  return s;
}
IceProperties ice(double h) {
  IceProperties p;
  p.thickness_m = Distribution{Distribution::Kind::Constant, h};
  p.density_kgpm3 = 900;
  return p;
}
}  // namespace

TEST_CASE("a level sheet covers the field rectangle and floats with its top at h (1 - rho_i / rho_w)", "[scenarios][icefield]") {
  const IceFieldResult r = generateIceField(levelSpec(0), ice(0.8), FluidProperties{}, TankSpec{});
  REQUIRE(r.level_ice.size() == 1);
  const LevelIce& l = r.level_ice[0];
  CHECK(test::shoelaceArea(l.outline_m) == Approx(60.0 * 20.0));   // CCW, the whole rectangle
  CHECK(l.convex_pieces_m.size() == 1);
  CHECK(l.thickness_m == 0.8);
  CHECK(l.top_z_m == Approx(0.8 * (1 - 900.0 / 1025.0)));
  CHECK(l.sigma_f_Pa == IceProperties{}.flexural_strength_Pa.value);
  CHECK(r.floes.empty());
  CHECK(r.stats.achieved_concentration == Approx(1.0));
}

TEST_CASE("a thickness slope cuts the sheet into strips with the thickness at their middle", "[scenarios][icefield]") {
  const double slope = 0.01;   // +1 % per metre: 60 % over the 60 m field -> 12 strips of 5 m, 5 % apart
  const IceFieldResult r = generateIceField(levelSpec(slope), ice(0.5), FluidProperties{}, TankSpec{});
  REQUIRE(r.level_ice.size() == 12);
  double area = 0;
  for (std::size_t k = 0; k < r.level_ice.size(); ++k) {
    const LevelIce& l = r.level_ice[k];
    area += test::shoelaceArea(l.outline_m);
    const double x_mid = 20 + 5.0 * (k + 0.5);
    CHECK(l.thickness_m == Approx(0.5 * (1 + slope * (x_mid - 20))));
    CHECK(l.top_z_m == Approx(l.thickness_m * (1 - 900.0 / 1025.0)));
    if (k > 0) CHECK(l.outline_m[0].x() == Approx(r.level_ice[k - 1].outline_m[1].x()));   // strips abut
  }
  CHECK(area == Approx(1200.0));
}

TEST_CASE("a slope that thins the sheet below zero is rejected", "[scenarios][icefield]") {
  CHECK_THROWS_WITH(generateIceField(levelSpec(-0.02), ice(0.5), FluidProperties{}, TankSpec{}),
                    Catch::Contains("level_thickness_slope"));
}
