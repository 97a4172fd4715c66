// The XDMF file shows the whole scene (issue 17, item 1): floes, the vessel's fluid mesh at each snapshot's
// pose and the tank. Oracles: every data item references an existing dataset of the stated size; the
// vessel's world vertices are its body-frame vertices moved by the snapshot pose (brute force over all
// vertices); between two snapshots of a tow, whose joint locks the attitude, they all move by the vessel's
// displacement; the tank's corners are [0, L] x [-W/2, W/2] x {-D, 0} by hand.
#include <catch2/catch.hpp>

#include "io/hdf5_file.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/step/simulation.hpp"

#include <pugixml.hpp>
#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <sstream>

using namespace icetank;

namespace {
std::uint64_t product(const std::string& dims) {
  std::istringstream s(dims);
  std::uint64_t m = 1;
  for (std::uint64_t d; s >> d;) m *= d;
  return m;
}
}  // namespace

TEST_CASE("the XDMF file holds floes, the moving vessel and the tank", "[scenarios][xdmf]") {
  const auto dir = std::filesystem::temp_directory_path() / ("icetank_test_xdmf_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  Scenario sc = loadScenario("default");
  sc.output.snapshot_interval_steps = 10;
  SimulationOptions o;
  o.output_directory = dir.string();
  o.steps = 20;
  {
    Simulation sim(sc, o);
    sim.run();
  }
  pugi::xml_document doc;
  REQUIRE(doc.load_file((dir / "result.xmf").c_str()));
  const pugi::xml_node domain = doc.child("Xdmf").child("Domain");
  std::map<std::string, pugi::xml_node> grids;
  for (const pugi::xml_node g : domain.children("Grid")) grids[g.attribute("Name").value()] = g;
  REQUIRE(grids.count("floes") == 1);
  REQUIRE(grids.count("vessel") == 1);
  REQUIRE(grids.count("tank") == 1);

  const Hdf5File h5((dir / "result.h5").string(), Hdf5File::Mode::ReadOnly);
  std::size_t items = 0;
  for (const pugi::xpath_node x : domain.select_nodes(".//DataItem")) {
    const std::string ref = x.node().child_value();
    const std::string dataset = ref.substr(ref.find(':') + 1);
    INFO(dataset);
    REQUIRE(h5.exists(dataset));
    std::uint64_t n = 1;
    for (std::uint64_t d : h5.shape(dataset)) n *= d;
    CHECK(n == product(x.node().attribute("Dimensions").value()));
    ++items;
  }
  CHECK(items > 0);

  // The vessel at three times (steps 0, 10, 20), as the floes.
  std::vector<double> times;
  std::vector<std::string> groups;
  for (const pugi::xml_node g : grids["vessel"].children("Grid")) {
    times.push_back(g.child("Time").attribute("Value").as_double());
    const std::string ref = g.child("Geometry").child("DataItem").child_value();
    groups.push_back(ref.substr(ref.find(':') + 1, ref.rfind('/') - ref.find(':') - 1));
  }
  REQUIRE(times.size() == 3);
  CHECK(times[2] == Approx(0.2).margin(1e-12));
  std::vector<double> floe_times;
  for (const pugi::xml_node g : grids["floes"].children("Grid")) floe_times.push_back(g.child("Time").attribute("Value").as_double());
  CHECK(floe_times == times);

  const auto body = h5.read<double>("/vessel/fluid_vertices_m");
  REQUIRE(body.size() > 30);
  std::vector<Eigen::Vector3d> p(3);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto pos = h5.read<double>(groups[k] + "/vessel_position_m");
    const auto q = h5.read<double>(groups[k] + "/vessel_orientation");   // x, y, z, w
    const Eigen::Quaterniond rot(q[3], q[0], q[1], q[2]);
    p[k] = Eigen::Vector3d(pos[0], pos[1], pos[2]);
    const auto world = h5.read<double>(groups[k] + "/vessel_fluid_vertices_m");
    REQUIRE(world.size() == body.size());
    double worst = 0;
    for (std::size_t i = 0; i < body.size(); i += 3) {
      const Eigen::Vector3d w = p[k] + rot * Eigen::Vector3d(body[i], body[i + 1], body[i + 2]);
      worst = std::max(worst, (w - Eigen::Vector3d(world[i], world[i + 1], world[i + 2])).norm());
    }
    CHECK(worst < 1e-12);
  }
  // The tow moves the vessel by 0.3 m/s * 0.2 s along x; every vertex moves with it (attitude locked).
  const auto w0 = h5.read<double>(groups[0] + "/vessel_fluid_vertices_m");
  const auto w2 = h5.read<double>(groups[2] + "/vessel_fluid_vertices_m");
  const Eigen::Vector3d d = p[2] - p[0];
  CHECK(d.x() == Approx(0.3 * 0.2).epsilon(1e-3));
  double worst = 0;
  for (std::size_t i = 0; i < w0.size(); i += 3)
    worst = std::max(worst, (Eigen::Vector3d(w2[i] - w0[i], w2[i + 1] - w0[i + 1], w2[i + 2] - w0[i + 2]) - d).norm());
  CHECK(worst < 1e-9);

  // The tank: 40 x 10 m, 2.5 m deep, walls on: the water plane and four walls.
  const auto c = h5.read<double>("/tank/xdmf_vertices_m");
  const std::vector<double> corners = {0, -5, -2.5, 40, -5, -2.5, 40, 5, -2.5, 0, 5, -2.5,
                                       0, -5, 0,    40, -5, 0,    40, 5, 0,    0, 5, 0};
  CHECK(c == corners);
  CHECK(h5.read<std::int64_t>("/tank/xdmf_part") == std::vector<std::int64_t>{1, 0, 0, 0, 0});
  std::filesystem::remove_all(dir);
}
