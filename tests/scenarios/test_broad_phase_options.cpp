// Broad-phase options as scenario elements (issue 19): they change how the pairs are found, and the margin
// how many pairs without contact are passed on, never the results. Oracles: the brute-force overlap test
// of the AABBs (grown by the margin) over all floe pairs of a built-in scene, and the default options' run,
// which a run with other options must reproduce bit for bit.
#include <catch2/catch.hpp>

#include "collision/broad_phase.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/scene/scene_builder.hpp"
#include "scenarios/step/simulation.hpp"

#include <vector>

using namespace icetank;

namespace {
Scenario withOptions(int cells_per_extent, double big_floe_factor, SimulationSettings::CellTable table,
                     double margin_per_extent = 0.005) {
  Scenario sc = loadScenario("default");
  sc.simulation.broad_phase_margin_per_extent = margin_per_extent;
  // The bow starts inside the ice field (at x = 8.6 m, the field from 8.1 m), so that the steps have contacts.
  sc.scene.vessel.initial_position_m.x() = 5.75;
  sc.simulation.broad_phase_cells_per_extent = cells_per_extent;
  sc.simulation.broad_phase_big_floe_factor = big_floe_factor;
  sc.simulation.broad_phase_cell_table = table;
  return sc;
}

// All floe-floe pairs whose AABBs grown by margin_m overlap (touching counts), by the O(N^2) test.
std::vector<BodyPair> bruteForceFloePairs(const World& w, double margin_m) {
  const auto lo = w.floes.aabb_min_m, hi = w.floes.aabb_max_m;
  std::vector<BodyPair> out;
  for (std::int64_t i = 0; i < w.floes.size(); ++i)
    for (std::int64_t j = i + 1; j < w.floes.size(); ++j) {
      bool hit = true;
      for (int c = 0; c < 3; ++c) hit = hit && lo(i, c) - margin_m <= hi(j, c) + margin_m && lo(j, c) - margin_m <= hi(i, c) + margin_m;
      if (hit) out.push_back({floeHandle(i), floeHandle(j)});
    }
  return out;
}
}  // namespace

TEST_CASE("the scenario's broad-phase options reach the broad phase, whose pairs match brute force",
          "[scenarios][broad_phase]") {
  using C = SimulationSettings::CellTable;
  for (const Scenario& sc : {withOptions(2, 4.0, C::Auto, 0.0), withOptions(5, 2.5, C::Sorted), withOptions(1, 50, C::Auto, 0.05)}) {
    const BroadPhase::Options o = BroadPhase::optionsFrom(sc.simulation);
    CHECK(o.margin_per_extent == sc.simulation.broad_phase_margin_per_extent);
    CHECK(o.cells_per_extent == sc.simulation.broad_phase_cells_per_extent);
    CHECK(o.big_floe_factor == sc.simulation.broad_phase_big_floe_factor);
    CHECK(o.force_sorted_cells == (sc.simulation.broad_phase_cell_table == C::Sorted));
    SceneInfo info;
    World w = buildWorld(sc, info);
    w.floes.updateAabbs();
    REQUIRE(w.floes.size() > 100);
    BroadPhase bp(o);
    std::vector<BodyPair> pairs;
    bp.findPairs(w, pairs);
    std::vector<BodyPair> floe_pairs;
    for (const BodyPair& p : pairs)
      if (!isRigid(p.a) && !isRigid(p.b)) floe_pairs.push_back(p);
    INFO("cells_per_extent " << o.cells_per_extent << ", big_floe_factor " << o.big_floe_factor);
    // The first call: every box is the AABB +- the margin.
    CHECK(bp.boxGrowth_m() >= 2e-10);   // the contact-breaking reach, with or without a margin
    CHECK((o.margin_per_extent > 0) == (bp.boxGrowth_m() > 1e-6));
    CHECK(floe_pairs == bruteForceFloePairs(w, bp.boxGrowth_m()));
    if (o.force_sorted_cells) CHECK_FALSE(bp.usedDenseCells());
  }
}

TEST_CASE("another cell size, big-floe factor, cell table or margin gives the default run's bits", "[scenarios][broad_phase]") {
  using C = SimulationSettings::CellTable;
  SimulationOptions quiet;
  quiet.write_output = false;
  quiet.steps = 60;
  Simulation reference(withOptions(2, 4.0, C::Auto), quiet);
  reference.run();
  REQUIRE(reference.lastRecord().contacts > 5);
  // Margin 0 re-queries every floe every step; 5 % of the floe size keeps most boxes and pairs for many steps.
  for (const Scenario& sc : {withOptions(5, 2.5, C::Sorted), withOptions(2, 4.0, C::Auto, 0.0), withOptions(3, 4.0, C::Auto, 0.05)}) {
    Simulation other(sc, quiet);
    other.run();
    INFO("margin " << sc.simulation.broad_phase_margin_per_extent << " of the extent, cells per extent " << sc.simulation.broad_phase_cells_per_extent);
    CHECK(other.lastRecord().contacts == reference.lastRecord().contacts);
    CHECK(other.stateHash() == reference.stateHash());
  }
}
