// Broad phase: the pair list equals a brute-force all-pairs AABB oracle on random fields (several sizes,
// floes of very different sizes, tilted floes, walls, a vessel, level ice, a dynamic body), is sorted and
// unique, and is the same at 1 and 2 threads and between calls that reuse the buffers, also when the
// chunks' fixed-size pair slots overflow and the chunks run again. With a margin (enlarged boxes kept
// between calls), over a history of moves the pairs equal the oracle on the broad phase's own boxes, which
// contain the floes' AABBs.
#include <catch2/catch.hpp>

#include "collision/broad_phase.hpp"
#include "kernels/random.hpp"
#include "kernels/runtime.hpp"
#include "level_ice_sheet.hpp"
#include "scenarios/bench/bench_scenes.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

using namespace icetank;

namespace {

struct Box {
  Eigen::Vector3d lo, hi;
};
bool overlap(const Box& a, const Box& b) {
  return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}

// Piece boxes of a rigid body, computed here from the raw geometry.
std::vector<Box> rawPieceBoxes(const World& w, std::size_t r) {
  std::vector<Box> out;
  for (const LevelIce& sheet : w.level_ice) {
    if (sheet.body != r) continue;
    for (const auto& poly : sheet.convex_pieces_m) {
      Box b{Eigen::Vector3d::Constant(1e300), Eigen::Vector3d::Constant(-1e300)};
      for (const auto& v : poly) {
        b.lo = b.lo.cwiseMin(Eigen::Vector3d(v.x(), v.y(), sheet.top_z_m - sheet.thickness_m));
        b.hi = b.hi.cwiseMax(Eigen::Vector3d(v.x(), v.y(), sheet.top_z_m));
      }
      out.push_back(b);
    }
    return out;
  }
  const RigidBody& rb = w.bodies[r];
  for (const auto& piece : rb.collision_pieces) {
    Box b{Eigen::Vector3d::Constant(1e300), Eigen::Vector3d::Constant(-1e300)};
    for (const auto& v : piece.vertices_m) {
      const Eigen::Vector3d x = rb.position_m + rb.orientation * v;
      b.lo = b.lo.cwiseMin(x);
      b.hi = b.hi.cwiseMax(x);
    }
    out.push_back(b);
  }
  return out;
}

// Piece boxes of a rigid body, computed here from the raw geometry, reaching 2e-10 m further as the broad
// phase's do (twice the narrow phase's contact-breaking distance, collision/detail/broad_phase_kernels.hpp).
std::vector<Box> pieceBoxes(const World& w, std::size_t r) {
  std::vector<Box> out = rawPieceBoxes(w, r);
  for (Box& b : out) {
    b.lo.array() -= 2e-10;
    b.hi.array() += 2e-10;
  }
  return out;
}

// All overlapping pairs, with `fb` as the floes' boxes (the rigid pieces' boxes from their geometry).
std::vector<BodyPair> bruteForce(const World& w, const std::vector<Box>& fb) {
  std::vector<BodyPair> out;
  const std::int64_t n = w.floes.size();
  for (std::int64_t i = 0; i < n; ++i)
    for (std::int64_t j = i + 1; j < n; ++j)
      if (overlap(fb[static_cast<std::size_t>(i)], fb[static_cast<std::size_t>(j)])) out.push_back({floeHandle(i), floeHandle(j)});
  for (std::size_t r = 0; r < w.bodies.size(); ++r) {
    const auto boxes = pieceBoxes(w, r);
    for (std::int64_t i = 0; i < n; ++i)
      for (const Box& b : boxes)
        if (overlap(b, fb[static_cast<std::size_t>(i)])) {
          out.push_back({floeHandle(i), rigidHandle(r)});
          break;
        }
    for (std::size_t s = r + 1; s < w.bodies.size(); ++s) {
      const RigidBody &A = w.bodies[r], &B = w.bodies[s];
      const bool vl = (A.role == BodyRole::Vessel && B.role == BodyRole::LevelIce) ||
                      (A.role == BodyRole::LevelIce && B.role == BodyRole::Vessel);
      if (!(A.isDynamic() || B.isDynamic() || vl)) continue;
      bool hit = false;
      for (const Box& a : boxes)
        for (const Box& b : pieceBoxes(w, s)) hit = hit || overlap(a, b);
      if (hit) out.push_back({rigidHandle(r), rigidHandle(s)});
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Box> floeAabbs(const World& w) {
  std::vector<Box> fb(static_cast<std::size_t>(w.floes.size()));
  for (std::int64_t i = 0; i < w.floes.size(); ++i) fb[static_cast<std::size_t>(i)] = {load3(w.floes.aabb_min_m, i), load3(w.floes.aabb_max_m, i)};
  return fb;
}

// The oracle on the floes' AABBs grown by the broad phase's reach without a margin: twice the narrow
// phase's contact-breaking distance (collision/broad_phase.cpp).
std::vector<BodyPair> bruteForce(const World& w) {
  std::vector<Box> fb = floeAabbs(w);
  for (Box& b : fb) {
    b.lo.array() -= 2e-10;
    b.hi.array() += 2e-10;
  }
  return bruteForce(w, fb);
}

Polygon2 randomPolygon(CounterRng& rng, const Eigen::Vector2d& c, double r) {
  std::vector<double> t(static_cast<std::size_t>(rng.integer(3, 9)));
  for (auto& a : t) a = rng.uniform(0, 2 * M_PI);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  Polygon2 p;
  for (double a : t) p.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  if (p.size() < 3) p = {c + Eigen::Vector2d(-r, -r), c + Eigen::Vector2d(r, -r), c + Eigen::Vector2d(0, r)};
  return p;
}

// n floes in a square of side `side_m`, a few of them giant; some tilted; optionally the rigid bodies.
World randomWorld(std::uint64_t seed, int n, double side_m, bool rigid) {
  World w;
  std::vector<FloeSpec> specs;
  for (int i = 0; i < n; ++i) {
    CounterRng rng(seed, RandomStream::IceField, 11, static_cast<std::uint64_t>(i));
    const double r = i % 97 == 5 ? rng.uniform(20, 60) : rng.uniform(0.3, 3.0);
    FloeSpec s;
    s.outline_world_m = randomPolygon(rng, {rng.uniform(0, side_m), rng.uniform(0, side_m)}, r);
    s.thickness_m = rng.uniform(0.2, 2.0);
    s.center_z_m = rng.uniform(-1.0, 1.0);
    specs.push_back(s);
  }
  w.floes.append(specs);
  for (int i = 0; i < n; i += 3) {   // tilt every third floe
    CounterRng rng(seed, RandomStream::IceField, 12, static_cast<std::uint64_t>(i));
    const Eigen::Quaterniond q = Eigen::AngleAxisd(rng.uniform(0, 0.8), Eigen::Vector3d(rng.uniform(-1, 1), 1, 0).normalized()) *
                                 loadQuat(w.floes.orientation, i);
    storeQuat(w.floes.orientation, i, q);
  }
  w.floes.updateAabbs();
  if (rigid) {
    addTankWalls(w, {0.5, 0.5}, {side_m - 0.5, side_m - 0.5}, 5.0);
    addBoxVessel(w, 1.0, 0.3 * side_m, {0.3 * side_m, 0.1 * side_m, 6.0});
    std::vector<Polygon2> strips;
    for (int k = 0; k < 5; ++k) {
      const double x0 = 0.6 * side_m + 0.08 * side_m * k;
      strips.push_back({{x0, 0.2 * side_m}, {x0 + 0.08 * side_m, 0.2 * side_m}, {x0 + 0.08 * side_m, 0.5 * side_m}, {x0, 0.5 * side_m}});
    }
    collision_test::addLevelIceSheet(w, "level", 0.5, 0.05, std::move(strips));
    RigidBody dyn;
    dyn.name = "drifting_box";
    dyn.role = BodyRole::Other;
    dyn.motion = MotionType::Dynamic;
    dyn.position_m = {0.5 * side_m, 0.8 * side_m, 0};
    dyn.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
    dyn.collision_pieces.push_back(makeBox({0, 0, 0}, {2, 1, 1}, "a"));
    dyn.collision_pieces.push_back(makeBox({3, 0, 0}, {1, 1, 1}, "b"));
    dyn.setMass(1000, {1, 1, 1});
    dyn.updateAabb();
    w.bodies.push_back(dyn);
  }
  return w;
}

void requireSortedUnique(const std::vector<BodyPair>& p) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    REQUIRE(p[k].a < p[k].b);
    if (k > 0) REQUIRE(p[k - 1] < p[k]);
  }
}

}  // namespace

TEST_CASE("broad-phase pairs equal the brute-force AABB oracle on random fields", "[collision][broad_phase]") {
  for (int n : {1, 10, 300, 3000}) {
    for (bool rigid : {false, true}) {
      const World w = randomWorld(100 + static_cast<std::uint64_t>(n), n, 6.0 * std::sqrt(static_cast<double>(n)) + 10, rigid);
      BroadPhase bp;
      std::vector<BodyPair> pairs;
      bp.findPairs(w, pairs);
      INFO("n = " << n << " rigid = " << rigid);
      requireSortedUnique(pairs);
      const auto oracle = bruteForce(w);
      CHECK(pairs.size() == oracle.size());
      CHECK(pairs == oracle);
      if (n >= 300) CHECK(bp.bigFloeCount() > 0);   // the giant floes were queried, not inserted
      if (n >= 300) CHECK(pairs.size() > static_cast<std::size_t>(n) / 2);
      const auto rigid_pairs = std::count_if(pairs.begin(), pairs.end(), [](const BodyPair& p) { return isRigid(p.b); });
      if (rigid && n >= 300) CHECK(rigid_pairs > 10);
    }
  }
}

TEST_CASE("the sorted-cell table and the dense table give the same pairs", "[collision][broad_phase]") {
  const World w = randomWorld(7, 2000, 250, true);
  BroadPhase dense, sorted(BroadPhase::Options{4.0, true});
  std::vector<BodyPair> a, b;
  dense.findPairs(w, a);
  sorted.findPairs(w, b);
  CHECK(dense.usedDenseCells());
  CHECK_FALSE(sorted.usedDenseCells());
  CHECK(a == b);
  CHECK(a == bruteForce(w));
}

TEST_CASE("every cell refinement gives the oracle's pairs, with dense and with sorted cells", "[collision][broad_phase]") {
  const World w = randomWorld(9, 1500, 200, true);
  const auto oracle = bruteForce(w);
  for (int cells = 1; cells <= 5; ++cells)
    for (bool sorted : {false, true}) {
      BroadPhase::Options o;
      o.cells_per_extent = cells;
      o.force_sorted_cells = sorted;
      BroadPhase bp(o);
      std::vector<BodyPair> pairs;
      bp.findPairs(w, pairs);
      INFO("cells_per_extent = " << cells << " sorted = " << sorted);
      CHECK(pairs == oracle);
    }
}

TEST_CASE("a field spread far apart falls back to sorted cells and still matches the oracle", "[collision][broad_phase]") {
  World w = randomWorld(8, 400, 100, false);
  // Move a cluster 10 km away: the dense grid would need millions of empty cells.
  for (std::int64_t i = 0; i < 50; ++i) w.floes.position_m(i, 0) += 1e4;
  w.floes.updateAabbs();
  BroadPhase bp;
  std::vector<BodyPair> pairs;
  bp.findPairs(w, pairs);
  CHECK_FALSE(bp.usedDenseCells());
  CHECK(pairs == bruteForce(w));
}

TEST_CASE("broad-phase pairs are identical at 1 and 2 threads and across buffer reuse", "[collision][broad_phase]") {
  Runtime* rt = Runtime::instance();
  REQUIRE(rt != nullptr);
  const int threads = rt->threads();
  World w = makeBenchmarkField(5000, 0.75, 2, 8, 1.0, 3);
  addBoxVessel(w, 1.0, 5.0);
  BroadPhase bp;
  std::vector<BodyPair> one, two, again;
  rt->setThreads(1);
  bp.findPairs(w, one);
  rt->setThreads(2);
  bp.findPairs(w, two);
  bp.findPairs(w, again);
  rt->setThreads(threads);
  CHECK(one == two);
  CHECK(two == again);
  CHECK(one == bruteForce(w));
  // After the floes move, the reused buffers give the new oracle answer.
  for (std::int64_t i = 0; i < w.floes.size(); ++i) w.floes.position_m(i, 0) += 0.5 * std::sin(static_cast<double>(i));
  w.floes.updateAabbs();
  bp.findPairs(w, again);
  CHECK(again == bruteForce(w));
}

TEST_CASE("chunks whose pairs overflow their slots run again and give the same pairs", "[collision][broad_phase]") {
  Runtime* rt = Runtime::instance();
  REQUIRE(rt != nullptr);
  const int threads = rt->threads();
  // 64-pair slots (no first guess): every chunk of the dense field overflows on the first call.
  BroadPhase::Options o;
  o.first_slot_pairs = 0;
  BroadPhase small(o), plain;
  const World dense = randomWorld(31, 4000, 150, true);
  const World sparse = randomWorld(32, 3000, 2000, false);
  const auto oracle = bruteForce(dense);
  REQUIRE(oracle.size() > 4 * 4000);   // many more than 64 pairs per chunk
  std::vector<BodyPair> a, b;
  for (int t : {1, 2}) {
    rt->setThreads(t);
    BroadPhase fresh(o);
    fresh.findPairs(dense, a);
    INFO("threads = " << t);
    CHECK(fresh.overflowReruns() == 1);
    CHECK(a == oracle);
  }
  rt->setThreads(2);
  // Sparse first (the slots shrink to its few pairs), then dense: the reused slots overflow and grow.
  small.findPairs(sparse, a);
  CHECK(a == bruteForce(sparse));
  const std::int64_t before = small.overflowReruns();
  small.findPairs(dense, a);
  CHECK(small.overflowReruns() == before + 1);
  CHECK(a == oracle);
  small.findPairs(dense, a);   // grown: no further re-run
  CHECK(small.overflowReruns() == before + 1);
  CHECK(a == oracle);
  plain.findPairs(dense, b);
  rt->setThreads(threads);
  CHECK(b == oracle);
}

namespace {
// Moves the floes of `w` for call `call` of a history: most drift by millimetres (their boxes are kept for
// several calls), some jump by decimetres and turn, a few are tilted, and every fifth call one floe is sent
// several cells away (it leaves its cell: handled as a big floe until the grid is rebuilt).
void moveFloes(World& w, int call) {
  const std::int64_t n = w.floes.size();
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t kind = (i * 7 + call) % 20;
    if (kind < 12) {
      w.floes.position_m(i, 0) += 0.004;
      w.floes.position_m(i, 1) -= 0.002 * static_cast<double>(i % 3);
    } else if (kind < 14) {
      w.floes.position_m(i, 0) -= 0.3;
      w.floes.position_m(i, 1) += 0.2;
      storeQuat(w.floes.orientation, i, Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ())) * loadQuat(w.floes.orientation, i));
    } else if (kind == 14) {
      storeQuat(w.floes.orientation, i, Eigen::Quaterniond(Eigen::AngleAxisd(0.004, Eigen::Vector3d::UnitX())) * loadQuat(w.floes.orientation, i));
    }   // else: at rest
  }
  if (call % 5 == 4) w.floes.position_m((call * 131) % n, 1) += 25.0;
  w.floes.updateAabbs();   // for the AABB oracle only: the broad phase computes its own boxes
}
}  // namespace

TEST_CASE("with a margin, the pairs over a history of moves are the overlaps of the enlarged boxes", "[collision][broad_phase]") {
  Runtime* rt = Runtime::instance();
  REQUIRE(rt != nullptr);
  const int threads = rt->threads();
  constexpr int kCalls = 30;
  std::vector<std::vector<BodyPair>> by_thread[2];
  for (int t : {1, 2}) {
    rt->setThreads(t);
    World w = randomWorld(41, 3000, 330, true);
    BroadPhase::Options o;
    o.margin_per_extent = 0.012;   // 5 cm on these floes (mean extent about 4 m)
    BroadPhase bp(o);
    std::int64_t incremental = 0, partly_refreshed = 0, with_strays = 0, big_at_rebuild = 0;
    for (int call = 0; call < kCalls; ++call) {
      if (call > 0) moveFloes(w, call);
      std::vector<BodyPair> pairs;
      bp.findPairs(w, pairs);
      INFO("threads " << t << ", call " << call);
      requireSortedUnique(pairs);
      // The broad phase's boxes contain the AABBs (by the margin at most), and its pairs are exactly theirs.
      std::vector<Box> boxes(static_cast<std::size_t>(w.floes.size()));
      for (std::int64_t i = 0; i < w.floes.size(); ++i) {
        Box& b = boxes[static_cast<std::size_t>(i)];
        bp.enlargedBox(i, b.lo, b.hi);
        REQUIRE((b.lo.array() <= load3(w.floes.aabb_min_m, i).array()).all());
        REQUIRE((b.hi.array() >= load3(w.floes.aabb_max_m, i).array()).all());
        REQUIRE((load3(w.floes.aabb_min_m, i) - b.lo).maxCoeff() <= 2.0 * bp.boxGrowth_m() + 1e-9);
      }
      REQUIRE(pairs == bruteForce(w, boxes));
      const auto aabb_pairs = bruteForce(w);
      REQUIRE(std::includes(pairs.begin(), pairs.end(), aabb_pairs.begin(), aabb_pairs.end()));
      REQUIRE(bp.boxGrowth_m() > 0.04);
      REQUIRE(bp.boxGrowth_m() < 0.06);
      if (!bp.rebuiltAll()) ++incremental;
      if (bp.refreshedFloes() > 0 && bp.refreshedFloes() < w.floes.size()) ++partly_refreshed;
      if (bp.rebuiltAll()) big_at_rebuild = bp.bigFloeCount();
      if (!bp.rebuiltAll() && bp.bigFloeCount() > big_at_rebuild) ++with_strays;
      by_thread[t - 1].push_back(pairs);
    }
    // The history exercised the paths: most calls kept boxes and pairs, some moved floes out of their cells.
    CHECK(incremental >= kCalls / 2);
    CHECK(partly_refreshed >= kCalls / 2);
    CHECK(with_strays > 0);
    CHECK(bp.fullRebuilds() < kCalls / 2);
  }
  rt->setThreads(threads);
  CHECK(by_thread[0] == by_thread[1]);
}

TEST_CASE("with a margin, a changed floe set rebuilds the boxes and pairs", "[collision][broad_phase]") {
  World w = randomWorld(43, 800, 170, false);
  BroadPhase::Options o;
  o.margin_per_extent = 0.012;
  BroadPhase bp(o);
  std::vector<BodyPair> pairs;
  bp.findPairs(w, pairs);
  bp.findPairs(w, pairs);
  CHECK_FALSE(bp.rebuiltAll());
  CHECK(bp.refreshedFloes() == 0);
  // Remove floe 0 and append a copy of floe 2 on top of it (floe 2 becomes floe 1): same count, new layout.
  FloeBatch batch;
  batch.remove_indices = {0};
  FloeSpec s;
  s.outline_world_m = w.floes.outlineWorld(2);
  s.thickness_m = 1.0;
  batch.append = {s};
  w.floes.applyBatch(batch, 0.0);
  REQUIRE(w.floes.size() == 800);
  bp.findPairs(w, pairs);
  CHECK(bp.rebuiltAll());
  std::vector<Box> boxes(800);
  for (std::int64_t i = 0; i < 800; ++i) bp.enlargedBox(i, boxes[static_cast<std::size_t>(i)].lo, boxes[static_cast<std::size_t>(i)].hi);
  CHECK(pairs == bruteForce(w, boxes));
  CHECK(std::find(pairs.begin(), pairs.end(), BodyPair{floeHandle(1), floeHandle(799)}) != pairs.end());
  // Another world with the same floe count is another layout too.
  World other = randomWorld(44, 800, 170, false);
  bp.findPairs(other, pairs);
  CHECK(bp.rebuiltAll());
  CHECK(bp.refreshedFloes() == 800);
  for (std::int64_t i = 0; i < 800; ++i) {
    Box& b = boxes[static_cast<std::size_t>(i)];
    bp.enlargedBox(i, b.lo, b.hi);
    CHECK((b.lo - (load3(other.floes.aabb_min_m, i).array() - bp.boxGrowth_m()).matrix()).norm() < 1e-12);
  }
  CHECK(pairs == bruteForce(other, boxes));
}
