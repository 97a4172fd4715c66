// Mesh–plane slicing of the hull (Metrikin 2014, Sec. 5.2.1, Fig. 17, 18, Alg. 4). Oracles: the exact section
// polygons of polyhedral hulls (box, n-gon prisms and frustums, the Wigley grid rows), the 1/cos law of a
// prism cut by a tilted plane, and the brute-force slicer for the Embree query.
#include "collision/hull_slicer.hpp"
#include "kernels/math/orientation.hpp"
#include "tests/solver/test_crushing_meshes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using namespace icetank;
using icetank::kPi;

namespace {

std::shared_ptr<const TriangleMesh> share(TriangleMesh m) { return std::make_shared<const TriangleMesh>(std::move(m)); }

std::vector<Eigen::Vector2d> loopPoints(const HullSection& s, std::size_t loop) {
  return {s.points_m.begin() + s.loop_offset[loop], s.points_m.begin() + s.loop_offset[loop + 1]};
}

double totalArea(const HullSection& s) {
  double a = 0;
  for (std::size_t l = 0; l < s.loopCount(); ++l) a += test::polygonArea(loopPoints(s, l));
  return a;
}

HullSection bruteSlice(const HullSlicer& slicer, const Eigen::Vector3d& pos, const Eigen::Quaterniond& q,
                       const SlicePlane& plane) {
  HullSection out;
  SliceScratch scratch;
  slicer.sliceBruteForce(pos, q, plane, out, scratch);
  return out;
}

HullSection embreeSlice(const HullSlicer& slicer, const Eigen::Vector3d& pos, const Eigen::Quaterniond& q,
                        const SlicePlane& plane, const SliceFootprint& fp) {
  HullSection out;
  SliceScratch scratch;
  slicer.slice(pos, q, plane, fp, out, scratch);
  return out;
}

const Eigen::Quaterniond kUpright = Eigen::Quaterniond::Identity();

}  // namespace

TEST_CASE("a box hull cut at its waterline gives the L x B rectangle, counter-clockwise", "[collision][slicing]") {
  const HullSlicer slicer(share(makeBoxMesh(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(10, 3, 2))));
  for (double z : {-2.5, -1.0, 0.0, 0.7}) {
    const SlicePlane plane = SlicePlane::horizontal(z);
    const HullSection s = embreeSlice(slicer, Eigen::Vector3d::Zero(), kUpright, plane,
                                      slicer.wholeHullFootprint(Eigen::Vector3d::Zero(), kUpright, plane));
    REQUIRE(s.loopCount() == 1);
    CHECK(test::polygonArea(loopPoints(s, 0)) == Approx(20.0 * 6.0).epsilon(1e-12));
    for (const auto& p : s.points_m) CHECK((std::abs(std::abs(p.x()) - 10) < 1e-12 || std::abs(std::abs(p.y()) - 3) < 1e-12));
    // The normal of each segment is the face it lies in: horizontal, along +-x or +-y.
    for (const auto& n : s.normals) CHECK(std::abs(n.z()) < 1e-15);
  }
}

TEST_CASE("a plane through the bottom face of a box gives no section, one through the deck the full rectangle",
          "[collision][slicing]") {
  // Vertices within 1e-8 m of the plane count as on it and on-plane counts as above (Alg. 4 guard, made
  // consistent): the bottom plane touches without cutting, the deck plane cuts along the deck edges.
  const HullSlicer slicer(share(makeBoxMesh(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(10, 3, 2))));
  CHECK(bruteSlice(slicer, Eigen::Vector3d::Zero(), kUpright, SlicePlane::horizontal(-3.0)).loopCount() == 0);
  CHECK(bruteSlice(slicer, Eigen::Vector3d::Zero(), kUpright, SlicePlane::horizontal(-3.0 + 5e-9)).loopCount() == 0);
  const HullSection deck = bruteSlice(slicer, Eigen::Vector3d::Zero(), kUpright, SlicePlane::horizontal(1.0));
  REQUIRE(deck.loopCount() == 1);
  CHECK(totalArea(deck) == Approx(120.0).epsilon(1e-12));
  CHECK(bruteSlice(slicer, Eigen::Vector3d::Zero(), kUpright, SlicePlane::horizontal(1.0 + 1e-6)).loopCount() == 0);
}

TEST_CASE("a rolled box cut by a horizontal plane gives a rectangle of width B / cos(roll)", "[collision][slicing]") {
  const HullSlicer slicer(share(makeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 3, 4))));
  for (double roll : {0.1, 0.3, -0.5}) {
    const Eigen::Quaterniond q = quaternionFromCardan(roll, 0, 0.7);   // rolled and yawed
    const Eigen::Vector3d pos(5, -2, 0.4);
    const SlicePlane plane = SlicePlane::horizontal(0.0);
    const HullSection s = embreeSlice(slicer, pos, q, plane, slicer.wholeHullFootprint(pos, q, plane));
    REQUIRE(s.loopCount() == 1);
    CHECK(totalArea(s) == Approx(20.0 * 6.0 / std::cos(roll)).epsilon(1e-12));
    // Every point lies on the plane and on the hull surface (the box in the body frame).
    for (const auto& p : s.points_m) {
      const Eigen::Vector3d body = q.conjugate() * (plane.toWorld(p) - pos);
      CHECK(std::abs(body.z()) < 4);
      CHECK((std::abs(std::abs(body.x()) - 10) < 1e-9 || std::abs(std::abs(body.y()) - 3) < 1e-9));
    }
  }
}

TEST_CASE("a vertical n-gon cylinder cut by tilted planes gives its polygon area over cos(tilt)", "[collision][slicing]") {
  const int n = 48;
  const double r = 2.0;
  const HullSlicer slicer(share(test::makeFrustumMesh(n, r, r, -5, 2)));
  const double base = test::regularPolygonArea(n, r);
  CHECK(base == Approx(kPi * r * r).epsilon(3e-3));   // the polygonal cylinder against the round one
  for (double tilt : {0.0, 0.2, 0.6}) {
    for (double z0 : {-3.0, -1.0, 0.0}) {   // the tilted planes stay clear of the caps
      const SlicePlane plane =
          SlicePlane::fromFrame(Eigen::Vector3d(0.1, -0.2, z0), Eigen::Quaterniond(Eigen::AngleAxisd(tilt, Eigen::Vector3d(1, 1, 0).normalized())));
      // The footprint (a floe's bounding circle) must reach the hull's side to find its loop.
      const HullSection s = embreeSlice(slicer, Eigen::Vector3d::Zero(), kUpright, plane, SliceFootprint{{0, 0}, 3.0});
      REQUIRE(s.loopCount() == 1);
      CHECK(totalArea(s) == Approx(base / std::cos(tilt)).epsilon(1e-9));
    }
  }
}

TEST_CASE("a cone (n-gon frustum) cut at height z gives the n-gon of radius r(z), with the facets' normals",
          "[collision][slicing]") {
  const int n = 36;
  const double r_bot = 1.0, r_top = 3.0, z_bot = -4.0, z_top = 2.0;
  const HullSlicer slicer(share(test::makeFrustumMesh(n, r_bot, r_top, z_bot, z_top)));
  // Facet normal of a frustum widening upwards: outward and down. The facet's apothem grows as
  // drho/dz = (r_top - r_bot) cos(pi/n) / (z_top - z_bot), so n_z = -drho/dz / sqrt(1 + drho/dz^2).
  const double slope = (r_top - r_bot) * std::cos(kPi / n) / (z_top - z_bot);
  const double nz = -slope / std::sqrt(1 + slope * slope);
  for (double z : {-3.5, -1.0, 0.0, 1.9}) {
    const double rz = r_bot + (r_top - r_bot) * (z - z_bot) / (z_top - z_bot);
    const HullSection s = bruteSlice(slicer, Eigen::Vector3d::Zero(), kUpright, SlicePlane::horizontal(z));
    REQUIRE(s.loopCount() == 1);
    CHECK(totalArea(s) == Approx(test::regularPolygonArea(n, rz)).epsilon(1e-9));
    for (const auto& nn : s.normals) CHECK(nn.z() == Approx(nz).epsilon(1e-12));
    // Each segment's normal is horizontal-outward at the segment's midpoint.
    for (std::uint32_t k = 0; k < s.loopSize(0); ++k) {
      const Eigen::Vector2d mid = 0.5 * (s.points_m[k] + s.points_m[(k + 1) % s.loopSize(0)]);
      CHECK(s.normals[k].head<2>().normalized().dot(mid.normalized()) > 0.99);
    }
  }
}

TEST_CASE("a cut within 1e-8 m of a ring of vertices gives exactly that ring, merged points and all",
          "[collision][slicing]") {
  const int n = 12;
  const HullSlicer slicer(share(test::makeFrustumMesh(n, 1.0, 2.0, -1.0, 1.0)));
  for (double z : {1.0 - 9e-9, 1.0, 1.0 + 9e-9}) {   // the top ring (and the deck) count as on the plane
    const HullSection s = bruteSlice(slicer, Eigen::Vector3d::Zero(), kUpright, SlicePlane::horizontal(z));
    REQUIRE(s.loopCount() == 1);
    CHECK(s.loopSize(0) == static_cast<std::uint32_t>(n));
    CHECK(totalArea(s) == Approx(test::regularPolygonArea(n, 2.0)).epsilon(1e-12));
  }
  // The bottom ring and cap lie in the plane: on-plane counts as above, so the plane touches without cutting.
  for (double z : {-1.0 - 9e-9, -1.0, -1.0 + 9e-9})
    CHECK(bruteSlice(slicer, Eigen::Vector3d::Zero(), kUpright, SlicePlane::horizontal(z)).loopCount() == 0);
}

TEST_CASE("a Wigley hull cut at a grid row gives that row's polygon; between rows it stays between them",
          "[collision][slicing]") {
  const test::WigleyGrid g{20.0, 3.0, 1.5, -1.2, 0.6, 60, 18};
  const HullSlicer slicer(share(test::makeWigleyMesh(g)));
  for (int j : {1, 6, 12, 17}) {
    const HullSection s = bruteSlice(slicer, Eigen::Vector3d::Zero(), kUpright, SlicePlane::horizontal(g.z(j)));
    REQUIRE(s.loopCount() == 1);
    CHECK(totalArea(s) == Approx(test::polygonArea(g.rowPolygon(j))).epsilon(1e-9));
    // Against the smooth hull: 2/3 L B (1 - (z/T)^2), within the discretisation error.
    const double c = g.z(j) / g.T;
    CHECK(totalArea(s) == Approx(2.0 / 3.0 * g.L * g.B * (1 - c * c)).epsilon(2e-3));
  }
  const double between = totalArea(bruteSlice(slicer, Eigen::Vector3d::Zero(), kUpright,
                                              SlicePlane::horizontal(0.5 * (g.z(13) + g.z(14)))));
  CHECK(between < test::polygonArea(g.rowPolygon(13)));
  CHECK(between > test::polygonArea(g.rowPolygon(14)));
}

TEST_CASE("a hull with two thruster boxes in its waterplane gives three closed counter-clockwise loops (Fig. 18)",
          "[collision][slicing]") {
  const HullSlicer slicer(share(test::mergeMeshes({makeBoxMesh(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(10, 3, 2)),
                                                   makeBoxMesh(Eigen::Vector3d(-12, 2, -1), Eigen::Vector3d(1, 0.5, 1.5)),
                                                   makeBoxMesh(Eigen::Vector3d(-12, -2, -1), Eigen::Vector3d(1, 0.5, 1.5))})));
  const SlicePlane plane = SlicePlane::horizontal(-0.5);
  const HullSection s = embreeSlice(slicer, Eigen::Vector3d::Zero(), kUpright, plane,
                                    slicer.wholeHullFootprint(Eigen::Vector3d::Zero(), kUpright, plane));
  REQUIRE(s.loopCount() == 3);
  std::vector<double> areas;
  for (std::size_t l = 0; l < 3; ++l) areas.push_back(test::polygonArea(loopPoints(s, l)));
  std::sort(areas.begin(), areas.end());
  CHECK(areas[0] == Approx(2.0).epsilon(1e-12));
  CHECK(areas[1] == Approx(2.0).epsilon(1e-12));
  CHECK(areas[2] == Approx(120.0).epsilon(1e-12));
  // A footprint around one thruster finds only that thruster's loop, complete.
  const HullSection one = embreeSlice(slicer, Eigen::Vector3d::Zero(), kUpright, plane, SliceFootprint{{-12.5, 2.0}, 0.8});
  REQUIRE(one.loopCount() == 1);
  CHECK(totalArea(one) == Approx(2.0).epsilon(1e-12));
  // A footprint away from the hull finds nothing.
  CHECK(embreeSlice(slicer, Eigen::Vector3d::Zero(), kUpright, plane, SliceFootprint{{0.0, 8.0}, 2.0}).loopCount() == 0);
}

TEST_CASE("Embree and brute-force slicing give the same loops, bit for bit, at any pose", "[collision][slicing]") {
  const test::WigleyGrid g{30.0, 4.0, 2.0, -1.8, 1.0, 80, 14};
  const HullSlicer slicer(share(test::mergeMeshes({test::makeWigleyMesh(g),
                                                   makeBoxMesh(Eigen::Vector3d(-16, 0, -0.5), Eigen::Vector3d(0.8, 0.8, 1.0))})));
  int compared = 0;
  for (int k = 0; k < 12; ++k) {
    const Eigen::Quaterniond q = quaternionFromCardan(0.05 * std::sin(k), 0.04 * std::cos(2 * k), 0.5 * k);
    const Eigen::Vector3d pos(0.3 * k, -0.2 * k, 0.05 * k - 0.3);
    const SlicePlane plane = SlicePlane::fromFrame(Eigen::Vector3d(1.0 * k - 4, 0.5, 0.1 * std::sin(k)),
                                                   quaternionFromCardan(0.03 * k, -0.02 * k, 0.3 * k));
    const HullSection brute = bruteSlice(slicer, pos, q, plane);
    const HullSection whole = embreeSlice(slicer, pos, q, plane, slicer.wholeHullFootprint(pos, q, plane));
    REQUIRE(brute.loopCount() >= 1);
    CHECK(whole.loop_offset == brute.loop_offset);
    CHECK(whole.points_m == brute.points_m);
    CHECK(whole.normals == brute.normals);
    CHECK(whole.triangles == brute.triangles);
    // A small footprint on the hull's side: each loop it returns is one of the brute-force loops.
    const Eigen::Vector2d side = plane.toPlane(pos + q * Eigen::Vector3d(2.0 - k, 0.5 * g.B, 0));
    const HullSection local = embreeSlice(slicer, pos, q, plane, SliceFootprint{side, 1.0});
    for (std::size_t l = 0; l < local.loopCount(); ++l) {
      bool found = false;
      for (std::size_t b = 0; b < brute.loopCount(); ++b) found |= loopPoints(local, l) == loopPoints(brute, b);
      CHECK(found);
      ++compared;
    }
  }
  CHECK(compared >= 8);
}

TEST_CASE("an open or inconsistently wound fluid mesh is rejected with a message naming the edge", "[collision][slicing]") {
  TriangleMesh open = makeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1));
  open.triangles.pop_back();
  open.buildConnectivity();
  CHECK_THROWS_WITH(HullSlicer(share(open)), Catch::Contains("not closed") && Catch::Contains("edge"));
  TriangleMesh flipped = makeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1));
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  flipped.buildConnectivity();
  CHECK_THROWS_WITH(HullSlicer(share(flipped)), Catch::Contains("not consistently oriented"));
  CHECK_THROWS_AS(HullSlicer(nullptr), std::invalid_argument);
}
