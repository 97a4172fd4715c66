// The World validation pass (kernels/world/world_validation.hpp): a good world passes, and each broken
// invariant is reported with the stage, the floe and the invariant. The oracle is the construction: every
// world below is good but for the one field each test breaks by hand. validateWorld is compiled in every
// build; the simulation calls it after each stage only in validation builds (tests/scenarios covers that).
#include <catch2/catch.hpp>

#include "kernels/world/world_validation.hpp"

#include <cmath>
#include <limits>
#include <string>

using namespace icetank;
using Catch::Matchers::Contains;

namespace {
// Three floes: two convex rectangles and a concave L given with its two convex pieces.
World goodWorld() {
  World w;
  std::vector<FloeSpec> specs(3);
  specs[0].outline_world_m = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  specs[1].outline_world_m = {{5, 0}, {6, 0}, {6, 3}, {5, 3}};
  specs[2].outline_world_m = {{10, 0}, {12, 0}, {12, 1}, {11, 1}, {11, 2}, {10, 2}};
  specs[2].convex_pieces_world_m = {{{10, 0}, {12, 0}, {12, 1}, {10, 1}}, {{10, 1}, {11, 1}, {11, 2}, {10, 2}}};
  w.floes.append(specs);
  w.bodies.emplace_back();
  return w;
}

// Moves vertex k of a quadrilateral to 30 % of the way from vertex `to` along the diagonal: the corner
// there becomes reflex (the two other corners lie on either side of the diagonal), the winding stays CCW.
void pullTowards(const Vec2Buffer& v, std::uint32_t k, std::uint32_t to) {
  for (int c = 0; c < 2; ++c) v(k, c) = v(to, c) + 0.3 * (v(k, c) - v(to, c));
}

std::string failureOf(const World& w, const char* stage) {
  try {
    validateWorld(w, stage);
  } catch (const WorldInvariantError& e) {
    return e.what();
  }
  return "(no failure)";
}
}  // namespace

TEST_CASE("a well-formed world passes the validation pass", "[kernels][validation]") {
  const World w = goodWorld();
  REQUIRE((w.floes.flags(2) & kFloeConcave) != 0);
  CHECK_NOTHROW(validateWorld(w, "broad_phase"));
}

TEST_CASE("a non-convex piece is reported with the stage and the floe id", "[kernels][validation]") {
  World w = goodWorld();
  // Piece 1 of the L (floe id 2), a quadrilateral ABCD: C moved onto the diagonal, near A, is a reflex corner.
  const std::uint32_t first = w.floes.piece_vertex_offset(w.floes.piece_offset(2) + 1);
  pullTowards(w.floes.piece_vertices_m, first + 2, first);
  const std::string msg = failureOf(w, "narrow_phase");
  CHECK_THAT(msg, Contains("after stage 'narrow_phase'") && Contains("floe id 2") && Contains("convex piece 1") &&
                      Contains("not convex"));
}

TEST_CASE("a convex floe whose outline is not convex or turns clockwise is reported", "[kernels][validation]") {
  World w = goodWorld();
  const std::uint32_t b = w.floes.vertex_offset(1);
  SECTION("a reflex corner") {
    pullTowards(w.floes.vertices_m, b + 2, b);
    CHECK_THAT(failureOf(w, "fracture"), Contains("floe id 1") && Contains("not convex"));
  }
  SECTION("clockwise") {
    for (int c = 0; c < 2; ++c) std::swap(w.floes.vertices_m(b + 1, c), w.floes.vertices_m(b + 3, c));
    CHECK_THAT(failureOf(w, "fracture"), Contains("floe id 1") && Contains("not counter-clockwise"));
  }
}

TEST_CASE("a NaN or infinite velocity, position or mass is reported", "[kernels][validation]") {
  World w = goodWorld();
  SECTION("velocity") {
    w.floes.velocity_mps(1, 2) = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(failureOf(w, "solve"), Contains("after stage 'solve'") && Contains("floe id 1") &&
                                          Contains("velocity_mps is not finite"));
  }
  SECTION("position") {
    w.floes.position_m(0, 0) = std::numeric_limits<double>::infinity();
    CHECK_THAT(failureOf(w, "integrate"), Contains("floe id 0") && Contains("position_m is not finite"));
  }
  SECTION("negative mass") {
    w.floes.mass_kg(2) = -1.0;
    CHECK_THAT(failureOf(w, "integrate"), Contains("floe id 2") && Contains("mass_kg"));
  }
  SECTION("a rigid body's angular velocity") {
    w.bodies[0].angular_velocity_radps.y() = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(failureOf(w, "solve"), Contains("rigid body 0") && Contains("angular_velocity_radps"));
  }
}

TEST_CASE("a duplicate floe id is reported", "[kernels][validation]") {
  World w = goodWorld();
  w.floes.id(2) = w.floes.id(0);
  CHECK_THAT(failureOf(w, "fracture"), Contains("floe id 0") && Contains("not unique"));
}

TEST_CASE("offsets that fall or leave fewer than three vertices are reported", "[kernels][validation]") {
  World w = goodWorld();
  SECTION("vertex offsets") {
    w.floes.vertex_offset(2) = w.floes.vertex_offset(1) + 2;
    CHECK_THAT(failureOf(w, "fracture"), Contains("floe id 1") && Contains("vertex_offset"));
  }
  SECTION("piece offsets") {
    w.floes.piece_offset(1) = 1;   // floe 0 would own a piece and floe 1 a negative count
    CHECK_THAT(failureOf(w, "fracture"), Contains("floe id 1") && Contains("piece_offset decreases"));
  }
}

TEST_CASE("a concave flag without pieces and an unknown material are reported", "[kernels][validation]") {
  World w = goodWorld();
  SECTION("flag") {
    w.floes.flags(0) |= kFloeConcave;
    CHECK_THAT(failureOf(w, "external_loads"), Contains("floe id 0") && Contains("kFloeConcave"));
  }
  SECTION("material") {
    w.floes.material(1) = 3;   // World::ice_materials holds one
    CHECK_THAT(failureOf(w, "external_loads"), Contains("floe id 1") && Contains("material"));
  }
}
