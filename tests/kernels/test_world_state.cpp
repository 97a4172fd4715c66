// The World's checkpoint section (kernels/world/world_state.hpp): a saved state loads back bit for bit into
// a World built from the same scenario, and a state that does not fit the scenario's World (a floe naming a
// material the scenario does not build, other rigid bodies or sheets) is refused with what does not fit,
// before any kernel can index past a table. Oracles: the construction (the saved values) and the counts.
#include <catch2/catch.hpp>

#include "kernels/world/world_state.hpp"

#include <cstring>
#include <string>
#include <vector>

using namespace icetank;
using Catch::Matchers::Contains;

namespace {
// Two floes of two materials, one rigid body; `materials` is the size of the scenario's material table.
World twoMaterialWorld(std::size_t materials) {
  World w;
  w.ice_materials.resize(materials);
  std::vector<FloeSpec> specs(2);
  specs[0].outline_world_m = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  specs[1].outline_world_m = {{5, 0}, {6, 0}, {6, 3}, {5, 3}};
  specs[1].material = 1;
  w.floes.append(specs);
  w.bodies.emplace_back();
  return w;
}

std::vector<unsigned char> saved(const World& w) {
  StateWriter out;
  saveWorldState(out, w);
  return out.bytes();
}

std::string refusalOf(const std::vector<unsigned char>& bytes, World& into) {
  StateReader in(bytes.data(), bytes.size());
  try {
    loadWorldState(in, into);
  } catch (const StateStreamError& e) {
    return e.what();
  }
  return "(loaded)";
}
}  // namespace

TEST_CASE("a saved world state loads back bit for bit into the scenario's World", "[kernels][checkpoint]") {
  World a = twoMaterialWorld(2);
  a.time_s = 12.5;
  a.step = 250;
  a.floes.velocity_mps(1, 0) = 0.125;
  a.bodies[0].position_m = {3.0, -1.0, 0.25};
  const std::vector<unsigned char> bytes = saved(a);

  World b = twoMaterialWorld(2);
  StateReader in(bytes.data(), bytes.size());
  REQUIRE_NOTHROW(loadWorldState(in, b));
  CHECK(in.atEnd());
  CHECK(b.time_s == a.time_s);
  CHECK(b.step == a.step);
  REQUIRE(b.floes.size() == 2);
  CHECK(b.floes.material(1) == 1);
  CHECK(b.floes.velocity_mps(1, 0) == 0.125);
  CHECK(b.bodies[0].position_m == a.bodies[0].position_m);
  CHECK(saved(b) == bytes);   // the whole section, byte for byte
}

TEST_CASE("a world state naming a material the scenario does not build is refused", "[kernels][checkpoint]") {
  const std::vector<unsigned char> bytes = saved(twoMaterialWorld(2));
  World one_material = twoMaterialWorld(1);   // the restart's scenario builds only material 0
  const World& w = one_material;
  const std::string msg = refusalOf(bytes, one_material);
  CHECK_THAT(msg, Contains("floe " + std::to_string(w.floes.id(1))) && Contains("names material 1") &&
                      Contains("the scenario builds 1"));
}

TEST_CASE("a world state with other rigid bodies or sheets than the scenario's is refused", "[kernels][checkpoint]") {
  const std::vector<unsigned char> bytes = saved(twoMaterialWorld(2));
  World two_bodies = twoMaterialWorld(2);
  two_bodies.bodies.emplace_back();
  CHECK_THAT(refusalOf(bytes, two_bodies), Contains("1 rigid bodies stored, the scenario builds 2"));

  World with_sheet = twoMaterialWorld(2);
  with_sheet.level_ice.emplace_back();
  CHECK_THAT(refusalOf(bytes, with_sheet), Contains("0 level ice sheets stored, the scenario builds 1"));
}

TEST_CASE("a truncated world state is refused, never read past its end", "[kernels][checkpoint]") {
  const std::vector<unsigned char> bytes = saved(twoMaterialWorld(2));
  for (std::size_t keep : {std::size_t(0), std::size_t(7), bytes.size() / 2, bytes.size() - 1}) {
    World w = twoMaterialWorld(2);
    const std::vector<unsigned char> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(keep));
    INFO("kept " << keep << " of " << bytes.size() << " bytes");
    CHECK(refusalOf(cut, w) != "(loaded)");
  }
}
