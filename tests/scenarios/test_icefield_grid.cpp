// Grid-distributed ice field (docs/icefield.md, "Grid field").
#include <catch2/catch.hpp>

#include "scenarios/icefield/ice_field.hpp"
#include "test_icefield_oracles.hpp"

using namespace icetank;

namespace {
IceFieldSpec gridSpec(IceFieldSpec::Shape shape, double c, double jitter = 0.1) {
  IceFieldSpec s;
  s.kind = IceFieldSpec::Kind::Grid;
  s.shape = shape;
  s.x_min_m = 2; s.x_max_m = 32; s.y_min_m = -5; s.y_max_m = 5;
  s.concentration = c;
  s.d_min_m = 0.5; s.d_max_m = 1.0;
  s.grid_jitter = jitter;
  s.seed = 3;
  return s;
}
const TankSpec kTank{40, 12, 3, true};
}  // namespace

TEST_CASE("a rectangular grid field has one floe per cell and exactly the target concentration", "[scenarios][icefield]") {
  for (double c : {0.3, 0.7, 0.95}) {
    const IceFieldSpec spec = gridSpec(IceFieldSpec::Shape::Rectangular, c);
    const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, kTank);
    CHECK(r.floes.size() == 30u * 10u);   // pitch d_max = 1 m on a 30 x 10 m field
    CHECK(r.stats.target_reached);
    CHECK(r.stats.achieved_concentration == Approx(c).epsilon(1e-9));
    CHECK(test::largestOverlap_m2(r.floes) == 0.0);
    CHECK(test::verticesOutside(r.floes, spec) == 0);
    CHECK(test::nonConvexCount(r.floes) == 0);
  }
}

TEST_CASE("without jitter every grid floe is centred on its cell", "[scenarios][icefield]") {
  const IceFieldSpec spec = gridSpec(IceFieldSpec::Shape::Rectangular, 0.5, 0.0);
  const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, kTank);
  for (std::size_t k = 0; k < r.floes.size(); ++k) {
    const auto& p = r.floes[k].outline_world_m;
    const Eigen::Vector2d centre = 0.25 * (p[0] + p[1] + p[2] + p[3]);
    const double i = static_cast<double>(k % 30), j = static_cast<double>(k / 30);
    CHECK(centre.x() == Approx(2.5 + i));
    CHECK(centre.y() == Approx(-4.5 + j));
  }
}

TEST_CASE("polygonal grid floes do not overlap and report when the target does not fit their cells", "[scenarios][icefield]") {
  for (double c : {0.4, 0.9}) {
    const IceFieldSpec spec = gridSpec(IceFieldSpec::Shape::Polygonal, c, 0.3);
    const IceFieldResult r = generateIceField(spec, IceProperties{}, FluidProperties{}, kTank);
    CHECK(test::largestOverlap_m2(r.floes) == 0.0);
    CHECK(test::verticesOutside(r.floes, spec) == 0);
    CHECK(test::nonConvexCount(r.floes) == 0);
    CHECK(r.stats.achieved_concentration <= c + 1e-9);
    if (r.stats.target_reached)
      CHECK(r.stats.achieved_concentration == Approx(c).margin(0.01));
    else
      CHECK_FALSE(r.stats.notes.empty());
  }
  // 40 % always fits: a Fig. 13 octagon fills well over half of its box.
  CHECK(generateIceField(gridSpec(IceFieldSpec::Shape::Polygonal, 0.4), IceProperties{}, FluidProperties{}, kTank)
            .stats.target_reached);
}

TEST_CASE("grid fields differ between seeds only in shapes and jitter", "[scenarios][icefield]") {
  IceFieldSpec a = gridSpec(IceFieldSpec::Shape::Polygonal, 0.5), b = a;
  b.seed = 4;
  const auto fa = generateIceField(a, IceProperties{}, FluidProperties{}, kTank).floes;
  const auto fb = generateIceField(b, IceProperties{}, FluidProperties{}, kTank).floes;
  REQUIRE(fa.size() == fb.size());
  CHECK(test::fieldDigest(fa) != test::fieldDigest(fb));
  CHECK(test::fieldDigest(fa) == test::fieldDigest(generateIceField(a, IceProperties{}, FluidProperties{}, kTank).floes));
}
