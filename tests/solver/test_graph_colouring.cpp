// Graph colouring of the constraint graph (docs/architecture.md "Parallelism and determinism", Box2D's constraint graph): no two
// manifolds of one colour share a dynamic body, static and kinematic bodies do not count, the vessel's
// manifolds are solved in order, overflow goes to the sequential part, and the colouring is deterministic
// and persistent.
#include "solver_test_scene.hpp"

#include <catch2/catch.hpp>

using namespace icetank;
using namespace icetank::test;

namespace {

// n manifolds between body 0 and bodies 1..n (body 0 counts iff hub_counts).
ColouringInput star(int n, bool hub_counts) {
  ColouringInput in;
  for (int k = 0; k < n; ++k) {
    in.body_a.push_back(0);
    in.body_b.push_back(k + 1);
    in.key_a.push_back(0);
    in.key_b.push_back(static_cast<std::uint64_t>(k + 1));
    in.mode.push_back(ManifoldMode::Colour);
  }
  in.body_counts.assign(static_cast<std::size_t>(n + 1), 1);
  in.body_counts[0] = hub_counts ? 1 : 0;
  return in;
}

}  // namespace

TEST_CASE("manifolds on one static body share a colour; a dynamic hub overflows past 32 colours",
          "[solver][colouring]") {
  GraphColouring g;
  Colouring out;
  g.colour(star(40, false), false, out);
  CHECK(out.colours == 1);
  CHECK(out.sequential.empty());
  g.colour(star(40, true), false, out);
  CHECK(out.colours == kMaxColours);
  CHECK(out.overflow == 40 - kMaxColours);
  CHECK(static_cast<std::int64_t>(out.sequential.size()) == 40 - kMaxColours);
  CHECK(colouringIsValid(star(40, true), out));
}

TEST_CASE("a field's colouring is valid, puts the vessel in the sequential part, and is deterministic",
          "[solver][colouring]") {
  World w = makeFieldScene(1500, 7);
  ContactBuffers contacts;
  solver_detail::makeNeighbourContacts(w, contacts, {});
  ContactSolver a, b;
  std::vector<PrismaticJoint> joints;
  SolverSettings settings;
  settings.persistent_colours = true;
  const SolverStats sa = a.solveVelocities(w, contacts, joints, settings, 0.01);
  REQUIRE(sa.manifolds > 1000);
  CHECK(colouringIsValid(a.colouringInput(), a.colouring()));
  // Brute force: every manifold touching the (dynamic) vessel is sequential, every other one coloured.
  const std::int64_t vessel = a.colouringInput().body_counts.size() > 0 ? w.floes.size() + w.vessel : -1;
  std::int64_t vessel_manifolds = 0;
  for (std::size_t m = 0; m < a.colouring().colour.size(); ++m) {
    const bool touches = a.colouringInput().body_a[m] == vessel || a.colouringInput().body_b[m] == vessel;
    vessel_manifolds += touches;
    CHECK((a.colouring().colour[m] == -1) == touches);
  }
  CHECK(vessel_manifolds > 10);
  CHECK(sa.sequential_manifolds == vessel_manifolds);
  // Same input, fresh solver: the same colours.
  World w2 = makeFieldScene(1500, 7);
  ContactBuffers contacts2;
  solver_detail::makeNeighbourContacts(w2, contacts2, {});
  b.solveVelocities(w2, contacts2, joints, settings, 0.01);
  CHECK(b.colouring().colour == a.colouring().colour);
  // Next step with the same pairs: every coloured manifold keeps its colour.
  const SolverStats again = a.solveVelocities(w, contacts, joints, settings, 0.01);
  CHECK(again.reused_colours == static_cast<std::int64_t>(a.colouring().order.size()));
  CHECK(colouringIsValid(a.colouringInput(), a.colouring()));
}

TEST_CASE("mass splitting colours the vessel's manifolds on copies of the vessel", "[solver][colouring]") {
  World w = makeFieldScene(1500, 7);
  ContactBuffers contacts;
  solver_detail::makeNeighbourContacts(w, contacts, {});
  ContactSolver solver;
  std::vector<PrismaticJoint> joints;
  SolverSettings settings;
  settings.vessel_constraints = SimulationSettings::VesselConstraints::MassSplitting;
  const SolverStats s = solver.solveVelocities(w, contacts, joints, settings, 0.01);
  CHECK(s.sequential_manifolds == s.overflow_manifolds);
  CHECK(s.vessel_copies > 10);
  CHECK(colouringIsValid(solver.colouringInput(), solver.colouring()));
}
