// Splitting fracture (Metrikin 2014 Sec. 5.5.2, Fig. 21-24) on hand-made floes whose cracks are known.
#include <catch2/catch.hpp>

#include "fracture/splitting.hpp"

#include <cmath>

using namespace icetank;
using V = Eigen::Vector2d;

namespace {
// A nucleated crack at `start` on a bottom edge, running up (n_break = +y), as initiateCrack would give it.
CrackInitiation crackUp(V start, int n_wedges, double bending_radius_m) {
  CrackInitiation c;
  c.radial_crack = true;
  c.n_wedges = n_wedges;
  c.wedge_angle_rad = M_PI / n_wedges;
  c.n_break = V(0, 1);
  c.crack_start_m = start - 1e-4 * c.n_break;   // moved off the edge by the inset (Sec. 5.5.1)
  c.crack_angle_rad = 0;                          // Alg. 7 for n_break = +y
  c.bending_radius_m = bending_radius_m;
  return c;
}
bool hasVertex(const Polygon2& p, V v, double tol = 1e-9) {
  for (const V& q : p)
    if ((q - v).norm() < tol) return true;
  return false;
}
const FractureThresholds kThresholds = scaledThresholds(1.0);
}  // namespace

TEST_CASE("a rectangle loaded mid-edge splits along the ray normal to the edge (Fig. 21, 24)", "[fracture][splitting]") {
  const Polygon2 rect = {{0, 0}, {10, 0}, {10, 4}, {0, 4}};
  // N = 4: rays at -90, -45, 0, 45, 90 degrees from n_break; the vertical one (length 4) is the shortest.
  const SplitResult r = trySplit(rect, crackUp(V(5, 0), 4, 3.0), 2.0, 5.0, kThresholds);
  REQUIRE(r.outcome == SplitOutcome::Split);
  CHECK(r.crack.length_m == Approx(4.0).epsilon(1e-12));
  CHECK((r.crack.start_m - V(5, 0)).norm() < 1e-12);
  CHECK((r.crack.end_m - V(5, 4)).norm() < 1e-12);
  for (const Polygon2& h : r.pieces) {
    CHECK(h.size() == 4);
    CHECK(signedArea(h) == Approx(20.0).epsilon(1e-12));   // CCW halves, 5 x 4 each
  }
  CHECK(hasVertex(r.pieces[0], V(10, 0)));   // first half: from the start counter-clockwise to the end
  CHECK(hasVertex(r.pieces[1], V(0, 4)));
}

TEST_CASE("the split criterion needs R_bending < length < S_k R_bending (Fig. 23)", "[fracture][splitting]") {
  const Polygon2 rect = {{0, 0}, {10, 0}, {10, 4}, {0, 4}};
  CHECK(trySplit(rect, crackUp(V(5, 0), 4, 4.5), 2.0, 5.0, kThresholds).outcome == SplitOutcome::TooShort);
  CHECK(trySplit(rect, crackUp(V(5, 0), 4, 1.5), 2.0, 5.0, kThresholds).outcome == SplitOutcome::TooLong);
  // A larger S_k lets the same crack run (S_k,2 of Fig. 23).
  CHECK(trySplit(rect, crackUp(V(5, 0), 4, 1.5), 3.0, 5.0, kThresholds).outcome == SplitOutcome::Split);
}

TEST_CASE("an odd number of wedges tilts the shortest crack by 90 / N degrees", "[fracture][splitting]") {
  const Polygon2 rect = {{0, 0}, {10, 0}, {10, 4}, {0, 4}};
  // N = 3: rays at -90, -30, 30, 90 degrees; the +-30 degree ones have length 4 / cos(30 deg).
  const SplitCrack c = shortestSplitCrack(rect, V(5, -1e-4), 0.0, 3, 1e-6);
  REQUIRE(c.found);
  const double expected = (4.0 + 1e-4) / std::cos(M_PI / 6) - 1e-4 / std::cos(M_PI / 6);
  CHECK(c.length_m == Approx(expected).epsilon(1e-12));
  CHECK(std::abs(c.end_m.x() - 5.0) == Approx((4.0 + 1e-4) * std::tan(M_PI / 6)).epsilon(1e-12));
}

TEST_CASE("a too narrow half rejects the split (R_size, Alg. 9)", "[fracture][splitting]") {
  const Polygon2 rect = {{0, 0}, {10, 0}, {10, 4}, {0, 4}};
  // Loaded 0.7 m from the corner, N = 2 (only the vertical ray enters): the left half is 0.7 x 4, side
  // ratio 5.7 > 5.
  CHECK(trySplit(rect, crackUp(V(0.7, 0), 2, 3.0), 2.0, 5.0, kThresholds).outcome == SplitOutcome::Narrow);
  CHECK(trySplit(rect, crackUp(V(0.7, 0), 2, 3.0), 2.0, 6.0, kThresholds).outcome == SplitOutcome::Split);
  // With N = 4 the 45 degree ray to the near side (0.99 m) is the shortest: too short to split at all.
  CHECK(trySplit(rect, crackUp(V(0.7, 0), 4, 3.0), 2.0, 5.0, kThresholds).outcome == SplitOutcome::TooShort);
}

TEST_CASE("a half below the flake area rejects the split", "[fracture][splitting]") {
  const Polygon2 rect = {{0, 0}, {0.1, 0}, {0.1, 0.04}, {0, 0.04}};
  // 0.05 x 0.04 m halves: 2e-3 m^2 is above the model-scale flake limit but below one at 10x geometric scale.
  CHECK(trySplit(rect, crackUp(V(0.05, 0), 4, 0.03), 2.0, 5.0, scaledThresholds(1.0)).outcome == SplitOutcome::Split);
  CHECK(trySplit(rect, crackUp(V(0.05, 0), 4, 0.03), 2.0, 5.0, scaledThresholds(10.0)).outcome == SplitOutcome::Flake);
}

TEST_CASE("on a concave floe the crack ends at the first edge it meets (Fig. 22)", "[fracture][splitting]") {
  // A "C": the line x = 4 meets the edges at y = 0, 2, 4 and 6; the crack runs from y = 0 to the smallest
  // positive p, y = 2, and cuts off the lower prong.
  const Polygon2 c_shape = {{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 4}, {6, 4}, {6, 6}, {0, 6}};
  const SplitResult r = trySplit(c_shape, crackUp(V(4, 0), 4, 1.5), 2.0, 5.0, kThresholds);
  REQUIRE(r.outcome == SplitOutcome::Split);
  CHECK((r.crack.end_m - V(4, 2)).norm() < 1e-12);
  CHECK(r.pieces[0].size() == 4);
  CHECK(signedArea(r.pieces[0]) == Approx(4.0).epsilon(1e-12));    // x 4..6, y 0..2
  CHECK(r.pieces[1].size() == 8);
  CHECK(signedArea(r.pieces[1]) == Approx(24.0).epsilon(1e-12));   // the rest of the 28 m^2 C
}

TEST_CASE("a crack through a vertex is found once and the vertex is not repeated (vertex guard)",
          "[fracture][splitting]") {
  // A house: the vertical ray from (1, 0) leaves through the apex (1, 6), where two edges meet.
  const Polygon2 house = {{0, 0}, {2, 0}, {2, 4}, {1, 6}, {0, 4}};
  SplitCrack c = shortestSplitCrack(house, V(1, -1e-4), 0.0, 2, 1e-6);   // N = 2: rays at -90, 0, 90 degrees
  REQUIRE(c.found);
  CHECK((c.end_m - V(1, 6)).norm() < 1e-12);
  const auto halves = splitAlongCrack(house, c, 1e-6);
  CHECK(halves[0].size() == 4);
  CHECK(halves[1].size() == 4);
  CHECK(signedArea(halves[0]) == Approx(5.0).epsilon(1e-12));
  CHECK(signedArea(halves[1]) == Approx(5.0).epsilon(1e-12));
}

TEST_CASE("rays that would run outside the floe are not cracks", "[fracture][splitting]") {
  // Start beside a convex corner, pointing away from the floe: no ray enters it.
  const Polygon2 rect = {{0, 0}, {10, 0}, {10, 4}, {0, 4}};
  CHECK_FALSE(shortestSplitCrack(rect, V(5, -1.0), M_PI, 4, 1e-6).found);
}
