// Scenario XML: every documented element lands in its Scenario field, overrides, and every kind of bad
// input gives an InputError naming the file, the element path and what is expected.
#include <catch2/catch.hpp>

#include "kernels/types/input_error.hpp"
#include "io/scenario_reader.hpp"

#include <pugixml.hpp>

#include <fstream>
#include <sstream>
#include <string>

using namespace icetank;
using Catch::Matchers::Contains;

namespace {

std::string data(const std::string& name) { return std::string(ICETANK_TEST_DATA_DIR) + "/" + name; }

// The message of the InputError that reading `xml` throws ("" when none is thrown).
std::string scenarioError(const std::string& xml, const std::vector<ScenarioOverride>& overrides = {}) {
  try {
    readScenarioText(xml, "case.xml", ".", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A scenario with `scene` as the body of <scene>.
std::string withScene(const std::string& scene) { return "<scenario><scene>" + scene + "</scene></scenario>"; }

const std::string kVessel = "<vessel><builtin_hull type=\"box\"/><initial_position_m x=\"10\"/></vessel>";

}  // namespace

TEST_CASE("an empty <scenario/> gives every default of kernels/types/scenario.hpp", "[io][scenario]") {
  const Scenario s = readScenarioFile(data("scenario_minimal.xml"));
  const Scenario d;
  CHECK(s.simulation.time_step_s == d.simulation.time_step_s);
  CHECK(s.simulation.steps == d.simulation.steps);
  CHECK(s.scene.tank.length_m == d.scene.tank.length_m);
  CHECK(s.scene.gravity_mps2 == d.scene.gravity_mps2);
  CHECK(s.scene.ice.thickness_m.kind == Distribution::Kind::Constant);
  CHECK(s.scene.ice.thickness_m.value == d.scene.ice.thickness_m.value);
  CHECK(!s.scene.vessel.present);
  CHECK(s.scene.ice_field.kind == IceFieldSpec::Kind::None);
  CHECK(s.output.directory == d.output.directory);
  CHECK(s.source_path == data("scenario_minimal.xml"));
  CHECK_THAT(s.source_text, Contains("<scenario/>"));
}

TEST_CASE("every element of the full example lands in its Scenario field", "[io][scenario]") {
  const Scenario s = readScenarioFile(data("scenario_full.xml"));
  const auto& sim = s.simulation;
  CHECK(sim.threads == 2);
  CHECK(sim.time_step_s == 0.005);
  CHECK(sim.steps == 4000);   // duration 20 s / 0.005 s
  CHECK(sim.solver == SimulationSettings::Solver::Apgd);
  CHECK(sim.solver_tolerance == 1e-3);
  CHECK(sim.solver_hull_tolerance == 0.02);
  CHECK(sim.solver_max_iterations == 250);
  CHECK(sim.solver_reference_speed_mps == 0.4);
  CHECK(sim.split_impulse_iterations == 12);
  CHECK(sim.seed == 42);
  CHECK(sim.friction == SimulationSettings::Friction::Pyramid);
  CHECK(sim.vessel_constraints == SimulationSettings::VesselConstraints::MassSplitting);
  CHECK(sim.split_impulse_beta0 == 0.6);
  CHECK(sim.broad_phase_cells_per_extent == 3);
  CHECK(sim.broad_phase_margin_per_extent == 0.004);
  CHECK(sim.broad_phase_big_floe_factor == 5);
  CHECK(sim.broad_phase_cell_table == SimulationSettings::CellTable::Sorted);
  const auto& v = s.scene.vessel;
  CHECK(v.present);
  CHECK(v.fluid_mesh_path == data("meshes/hull_fluid.obj"));   // relative to the scenario's directory
  CHECK(v.collision_mesh_path == data("meshes/hull_pieces.obj"));
  CHECK(v.builtin_hull.empty());
  CHECK(v.scale == 0.025);
  CHECK(v.mass_kg == 120.5);
  REQUIRE(v.center_of_gravity_m);
  CHECK(*v.center_of_gravity_m == Eigen::Vector3d(0.1, 0, -0.05));
  REQUIRE(v.inertia_kgm2);
  Eigen::Matrix3d inertia;
  inertia << 10, 0.5, -0.2, 0.5, 40, 0.1, -0.2, 0.1, 45;
  CHECK(*v.inertia_kgm2 == inertia);
  CHECK(v.initial_position_m == Eigen::Vector3d(5, 0.5, -0.02));
  CHECK(v.initial_rpy_rad == Eigen::Vector3d(0.01, -0.02, 0.03));
  CHECK(v.initial_velocity_mps == Eigen::Vector3d(0.2, 0, 0));
  CHECK(v.initial_angular_velocity_radps == Eigen::Vector3d(0, 0, 0.001));
  const auto& t = s.scene.tank;
  CHECK((t.length_m == 80 && t.width_m == 10 && t.depth_m == 2.5 && !t.walls));
  CHECK(s.scene.gravity_mps2 == Eigen::Vector3d(0, 0, -9.80665));
  const auto& ice = s.scene.ice;
  CHECK(ice.density_kgpm3 == 910);
  CHECK(ice.thickness_m.kind == Distribution::Kind::Normal);
  CHECK((ice.thickness_m.value == 0.03 && ice.thickness_m.spread == 0.003));
  CHECK((ice.thickness_m.min == 0.02 && ice.thickness_m.max == 0.05));
  CHECK(ice.flexural_strength_Pa.kind == Distribution::Kind::LogNormal);
  CHECK((ice.flexural_strength_Pa.value == 30000 && ice.flexural_strength_Pa.spread == 0.2));
  CHECK(ice.compressive_strength_Pa.kind == Distribution::Kind::Uniform);
  CHECK((ice.compressive_strength_Pa.value == 80000 && ice.compressive_strength_Pa.spread == 20000));
  CHECK((ice.compressive_strength_Pa.min == 60000 && ice.compressive_strength_Pa.max == 100000));
  CHECK(ice.youngs_modulus_Pa == 5e7);
  CHECK(ice.poisson_ratio == 0.33);
  CHECK(!ice.breakable);
  CHECK(ice.breakable_length_ratio == 15);
  CHECK(ice.split_length_factor == 2.5);
  CHECK(ice.narrowness_ratio == 4);
  CHECK(ice.geometric_scale == 0.025);
  const auto& f = s.scene.fluid;
  CHECK(f.density_kgpm3 == 1000);
  CHECK(f.form_drag_coefficient == 0.9);
  CHECK(f.skin_drag_coefficient == 0.001);
  CHECK(f.angular_drag_coefficient == 0.2);
  CHECK(f.angular_drag_model == AngularDragModel::Catto);
  CHECK(f.current_mps == Eigen::Vector3d(-0.1, 0.02, 0));
  CHECK(f.current_turn_rate_radps == 0.001);
  CHECK(f.ice_initial_velocity_mps == Eigen::Vector3d(-0.05, 0, 0));
  const auto& c = s.scene.contact;
  CHECK((c[0].static_friction == 0.35 && c[0].kinetic_friction == 0.3 && c[0].restitution == 0.1));
  CHECK((c[1].static_friction == 0.06 && c[1].kinetic_friction == 0.05 && c[1].restitution == 0.2));
  CHECK((c[2].static_friction == 0.5 && c[2].kinetic_friction == 0.4 && c[2].restitution == 0.3));
  const auto& field = s.scene.ice_field;
  CHECK(field.kind == IceFieldSpec::Kind::Random);
  CHECK((field.x_min_m == 10 && field.x_max_m == 70 && field.y_min_m == -4 && field.y_max_m == 4.5));
  CHECK(field.concentration == 0.6);
  CHECK(field.seed == 7);
  CHECK(field.shape == IceFieldSpec::Shape::Rectangular);
  CHECK((field.d_min_m == 0.2 && field.d_max_m == 0.8 && field.n_size == 4 && field.d_lim == 2.5));
  CHECK((field.n_ver == 9 && field.t_m == 0.05 && field.n_fails == 500));
  CHECK((field.j_pos == 0.2 && field.j_rot == 0.3 && field.n_expand == 5 && field.n_trials == 32));
  CHECK(field.margin_b_m == 0.5);
  CHECK(field.grid_jitter == 0.2);
  CHECK(field.size_law == IceFieldSpec::SizeLaw::LogNormal);
  CHECK((field.size_exponent == 2.5 && field.size_median_m == 0.4 && field.size_sigma == 0.3));
  CHECK(field.level_thickness_slope == 0.01);
  const auto& type = s.scene.type;
  CHECK(type.kind == SimulationType::Kind::Towing);
  CHECK((type.towing.speed_mps == 0.25 && type.towing.distance_m == 15));
  REQUIRE(type.towing.joint_height_m);
  CHECK(*type.towing.joint_height_m == 0.1);
  CHECK(type.towing.carriage_height_m == 1.5);
  CHECK(type.towing.stop_time_s == 3);
  REQUIRE(s.scene.full_scale.lambda);
  CHECK(*s.scene.full_scale.lambda == 40);
  CHECK(s.scene.full_scale.water_density_kgpm3 == 1030);
  const auto& o = s.output;
  CHECK(o.directory == "out/towing");
  CHECK(o.csv_file == "loads.csv");
  CHECK(o.hdf5_file.empty());   // <hdf5_file></hdf5_file>: no HDF5 output
  CHECK(o.digits == 8);
  CHECK(o.channels == std::vector<std::string>{"contact_load", "joint_load", "pose"});
  CHECK(o.snapshot_interval_steps == 50);
  CHECK(o.console_interval_steps == 100);
  CHECK(o.vessel_contacts_every_step);
}

TEST_CASE("dynamic positioning, mooring lines, thrust and built-in hull parameters are read",
          "[io][scenario]") {
  const Scenario dp = readScenarioFile(data("scenario_dp.xml"));
  CHECK(dp.scene.vessel.builtin_hull == "ship");
  CHECK(dp.scene.vessel.builtin_parameters ==
        std::vector<std::pair<std::string, double>>{{"length_m", 90}, {"beam_m", 20}, {"draft_m", 8}, {"depth_m", 14}});
  CHECK(dp.scene.ice_field.kind == IceFieldSpec::Kind::File);
  CHECK(dp.scene.ice_field.floe_file_path == data("field.floes"));
  const DpSpec& d = dp.scene.type.dp;
  CHECK(dp.scene.type.kind == SimulationType::Kind::Dp);
  CHECK(d.setpoint == Eigen::Vector3d(50, 1, 0.1));
  CHECK(d.kp == Eigen::Vector3d(1e5, 2e5, 3e7));
  CHECK(d.ki == Eigen::Vector3d(10, 20, 30));
  CHECK(d.kd == Eigen::Vector3d(1e6, 2e6, 3e8));
  CHECK(d.max_thrust == Eigen::Vector3d(1e6, 5e5, 1e8));
  CHECK(d.reference_filter_period_s == 20);

  const Scenario m = readScenarioFile(data("scenario_moored.xml"));
  REQUIRE(m.scene.type.mooring.size() == 2);
  const MooringLine& a = m.scene.type.mooring[0];
  const MooringLine& b = m.scene.type.mooring[1];
  CHECK(a.anchor_m == Eigen::Vector3d(-100, 0, -50));
  CHECK(a.fairlead_body_m == Eigen::Vector3d(-10, 0, -5));
  CHECK((a.stiffness_Npm == 1e5 && a.pretension_N == 2e5 && a.model == MooringLine::Model::LinearSpring));
  CHECK((b.model == MooringLine::Model::Catenary && b.weight_per_length_Npm == 800 && b.length_m == 300));
  CHECK(m.simulation.steps == 5);

  const Scenario f = readScenarioFile(data("scenario_free.xml"));
  CHECK(f.scene.type.kind == SimulationType::Kind::FreeRunning);
  CHECK(f.scene.type.thrust_force_N == Eigen::Vector3d(1e6, 0, 0));
  CHECK(f.scene.type.thrust_torque_Nm == Eigen::Vector3d(0, 0, 1e5));
  CHECK(f.scene.ice_field.kind == IceFieldSpec::Kind::Level);
  CHECK(f.scene.ice.thickness_m.value == 0.5);
}

TEST_CASE("overrides set elements and attributes before reading, creating missing elements", "[io][scenario]") {
  const std::vector<ScenarioOverride> o = {{"scene/ice/thickness_m", "0.7"},
                                           {"scene/fluid/current_mps@x", "-0.3"},
                                           {"simulation/time_step_s", "0.02"},
                                           {"/scenario/scene/tank/length_m", "300"}};
  std::ifstream in(data("scenario_full.xml"));
  std::stringstream text;
  text << in.rdbuf();
  const Scenario s = readScenarioText(text.str(), "full.xml", ".", o);
  CHECK(s.scene.ice.thickness_m.kind == Distribution::Kind::Constant);   // the value replaced the distribution
  CHECK(s.scene.ice.thickness_m.value == 0.7);
  CHECK(s.scene.fluid.current_mps == Eigen::Vector3d(-0.3, 0.02, 0));
  CHECK(s.simulation.time_step_s == 0.02);
  CHECK(s.simulation.steps == 1000);   // duration 20 s at the new time step
  CHECK(s.scene.tank.length_m == 300);
  CHECK_THAT(s.source_text, Contains("<length_m>300</length_m>"));   // the text that ran
  const Scenario m = readScenarioText("<scenario/>", "m.xml", ".", {{"scene/ice/density_kgpm3", "920"}});
  CHECK(m.scene.ice.density_kgpm3 == 920);
  CHECK_THAT(scenarioError("<scenario/>", {{"scene/ice/thicknes_m", "1"}}),
             Contains("/scenario/scene/ice/thicknes_m") && Contains("unknown element") && Contains("override"));
  CHECK_THAT(scenarioError("<scenario/>", {{"scene/ice/thickness_m", "thick"}}),
             Contains("not a number") && Contains("override"));
}

TEST_CASE("a typo in an element or attribute name is refused with the accepted names", "[io][scenario][errors]") {
  CHECK_THAT(scenarioError(withScene("<ice><thicknes_m>1</thicknes_m></ice>")),
             Contains("case.xml: /scenario/scene/ice/thicknes_m: unknown element") && Contains("thickness_m"));
  CHECK_THAT(scenarioError("<scenario><simulaton/></scenario>"),
             Contains("/scenario/simulaton") && Contains("simulation"));
  CHECK_THAT(scenarioError(withScene("<fluid><current_mps x=\"1\" w=\"2\"/></fluid>")),
             Contains("/scenario/scene/fluid/current_mps@w: unknown attribute") && Contains("x, y, z"));
  CHECK_THAT(scenarioError(withScene("<tank><length_m unit=\"ft\">3</length_m></tank>")),
             Contains("/scenario/scene/tank/length_m@unit"));
  CHECK_THAT(scenarioError(withScene("<tank><length_m>3</length_m><length_m>4</length_m></tank>")),
             Contains("given twice"));
}

TEST_CASE("non-numeric and out-of-range values are refused with the accepted range", "[io][scenario][errors]") {
  CHECK_THAT(scenarioError("<scenario><simulation><time_step_s>0.01s</time_step_s></simulation></scenario>"),
             Contains("/scenario/simulation/time_step_s") && Contains("'0.01s' is not a number") && Contains("> 0"));
  CHECK_THAT(scenarioError("<scenario><simulation><time_step_s>0</time_step_s></simulation></scenario>"),
             Contains("out of range") && Contains("> 0"));
  CHECK_THAT(scenarioError(withScene("<ice><thickness_m>-0.5</thickness_m></ice>")),
             Contains("/scenario/scene/ice/thickness_m") && Contains("-0.5 is out of range"));
  CHECK_THAT(scenarioError(withScene("<ice_field kind=\"random\"><concentration>1.2</concentration></ice_field>")),
             Contains("/scenario/scene/ice_field/concentration") && Contains("in [0, 1]"));
  CHECK_THAT(scenarioError("<scenario><simulation><steps>12.5</steps></simulation></scenario>"),
             Contains("/scenario/simulation/steps") && Contains("not an integer"));
  CHECK_THAT(scenarioError("<scenario><simulation><friction>coulomb</friction></simulation></scenario>"),
             Contains("/scenario/simulation/friction") && Contains("isotropic, pyramid"));
  CHECK_THAT(scenarioError(withScene("<vessel><builtin_hull type=\"box\"/><initial_rpy_rad yaw=\"90\"/></vessel>")),
             Contains("initial_rpy_rad@yaw") && Contains("in [-7, 7]"));
  CHECK_THAT(scenarioError(withScene("<ice><thickness_m dist=\"normal\" mean=\"1\" std=\"0.2\"/></ice>")),
             Contains("thickness_m@min") && Contains("required"));
  CHECK_THAT(scenarioError(withScene("<ice><thickness_m dist=\"gamma\" mean=\"1\"/></ice>")),
             Contains("thickness_m@dist") && Contains("lognormal"));
  CHECK_THAT(scenarioError(withScene("<ice><thickness_m dist=\"uniform\" min=\"2\" max=\"1\"/></ice>")),
             Contains("min > max"));
  CHECK_THAT(scenarioError(withScene(
                 "<vessel><builtin_hull type=\"box\"/><inertia_kgm2 xx=\"1\" yy=\"1\" zz=\"3\"/></vessel>")),
             Contains("/scenario/scene/vessel/inertia_kgm2") && Contains("sum of the other two"));
  CHECK_THAT(scenarioError("<scenario><output><channels>pose loads</channels></output></scenario>"),
             Contains("/scenario/output/channels") && Contains("'loads' is not a channel"));
}

TEST_CASE("broad-phase options out of their range are refused with the element and the range", "[io][scenario][errors]") {
  const auto sim = [](const std::string& body) { return "<scenario><simulation>" + body + "</simulation></scenario>"; };
  CHECK_THAT(scenarioError(sim("<broad_phase_cells_per_extent>0</broad_phase_cells_per_extent>")),
             Contains("case.xml: /scenario/simulation/broad_phase_cells_per_extent") && Contains("out of range") &&
                 Contains("[1, 64]"));
  CHECK_THAT(scenarioError(sim("<broad_phase_cells_per_extent>2.5</broad_phase_cells_per_extent>")),
             Contains("/scenario/simulation/broad_phase_cells_per_extent") && Contains("not an integer"));
  CHECK_THAT(scenarioError(sim("<broad_phase_margin_per_extent>0.5</broad_phase_margin_per_extent>")),
             Contains("case.xml: /scenario/simulation/broad_phase_margin_per_extent") && Contains("out of range"));
  CHECK_THAT(scenarioError(sim("<broad_phase_margin_per_extent>-0.001</broad_phase_margin_per_extent>")),
             Contains("/scenario/simulation/broad_phase_margin_per_extent") && Contains("out of range"));
  CHECK_THAT(scenarioError(sim("<broad_phase_big_floe_factor>1.5</broad_phase_big_floe_factor>")),
             Contains("/scenario/simulation/broad_phase_big_floe_factor") && Contains("[2, 1000]"));
  CHECK_THAT(scenarioError(sim("<broad_phase_cell_table>dense</broad_phase_cell_table>")),
             Contains("/scenario/simulation/broad_phase_cell_table") && Contains("auto, sorted"));
}

TEST_CASE("missing required values and combinations that cannot run are refused", "[io][scenario][errors]") {
  CHECK_THAT(scenarioError(withScene(kVessel + "<simulation_type kind=\"towing\"/>")),
             Contains("/scenario/scene/simulation_type/towing/speed_mps") && Contains("speed > 0"));
  CHECK_THAT(scenarioError(withScene(kVessel + "<simulation_type kind=\"towing\"><towing><distance_m>3</distance_m>"
                                               "</towing></simulation_type>")),
             Contains("speed_mps: is required"));
  CHECK_THAT(scenarioError(withScene(kVessel + "<simulation_type kind=\"dp\"><dp/></simulation_type>")),
             Contains("/scenario/scene/simulation_type/dp") && Contains("at least one gain"));
  CHECK_THAT(scenarioError(withScene("<simulation_type kind=\"dp\"/>")), Contains("needs a <vessel>"));
  CHECK_THAT(scenarioError(withScene(kVessel + "<simulation_type kind=\"dp\"><towing><speed_mps>1</speed_mps>"
                                               "</towing></simulation_type>")),
             Contains("/scenario/scene/simulation_type/towing") && Contains("only read for kind=\"towing\""));
  CHECK_THAT(scenarioError(withScene(kVessel + "<simulation_type/>")), Contains("@kind: is required"));
  CHECK_THAT(scenarioError(withScene("<ice_field kind=\"random\"><d_min_m>2</d_min_m><d_max_m>1</d_max_m>"
                                     "</ice_field>")),
             Contains("/scenario/scene/ice_field/d_min_m") && Contains("d_min_m <= d_max_m"));
  CHECK_THAT(scenarioError(withScene("<ice_field kind=\"grid\"><x_max_m>150</x_max_m></ice_field>")),
             Contains("/scenario/scene/ice_field") && Contains("outside the tank"));
  CHECK_THAT(scenarioError(withScene("<ice_field kind=\"file\"/>")), Contains("floe_file: is required"));
  CHECK_THAT(scenarioError(withScene("<vessel><scale>2</scale></vessel>")),
             Contains("/scenario/scene/vessel") && Contains("no hull"));
  CHECK_THAT(scenarioError(withScene("<vessel><fluid_mesh>a.obj</fluid_mesh></vessel>")),
             Contains("collision_mesh: is required"));
  CHECK_THAT(scenarioError(withScene("<vessel><builtin_hull type=\"box\"/><fluid_mesh>a.obj</fluid_mesh></vessel>")),
             Contains("either <builtin_hull>"));
  CHECK_THAT(scenarioError(withScene("<vessel><builtin_hull type=\"tanker\"/></vessel>")),
             Contains("builtin_hull@type") && Contains("wigley"));
  CHECK_THAT(scenarioError(withScene("<vessel><builtin_hull type=\"box\" length_m=\"long\"/></vessel>")),
             Contains("builtin_hull@length_m") && Contains("not a number"));
  CHECK_THAT(scenarioError(withScene(kVessel + "<simulation_type kind=\"moored\"><mooring><line><model>catenary"
                                               "</model></line></mooring></simulation_type>")),
             Contains("mooring/line[1]") && Contains("catenary needs"));
  CHECK_THAT(scenarioError(withScene("<contact><ice_ice><static_friction>0.1</static_friction><kinetic_friction>0.2"
                                     "</kinetic_friction></ice_ice></contact>")),
             Contains("/scenario/scene/contact/ice_ice/kinetic_friction") && Contains("<= static_friction"));
  CHECK_THAT(scenarioError("<scenario><simulation><steps>10</steps><duration_s>1</duration_s></simulation>"
                           "</scenario>"),
             Contains("duration_s") && Contains("together with <steps>"));
}

TEST_CASE("a file that is not a scenario gives an InputError, never a crash", "[io][scenario][errors]") {
  CHECK_THAT(scenarioError("<scenario><simulation>\n<steps>3</steps>\n</scenario>"),
             Contains("case.xml: line 3") && Contains("not well-formed XML"));
  CHECK_THAT(scenarioError("time_step_s = 0.01\n"), Contains("not well-formed XML"));
  CHECK_THAT(scenarioError(""), Contains("empty"));
  CHECK_THAT(scenarioError("  \n "), Contains("empty"));
  CHECK_THAT(scenarioError("<simulation/>"), Contains("root element must be <scenario>"));
  CHECK_THAT(scenarioError(std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)), Contains("case.xml"));
  CHECK_THAT(scenarioError(withScene("<ice>3</ice>")), Contains("/scenario/scene/ice") && Contains("holds text"));
  try {
    readScenarioFile(data("no_such_scenario.xml"));
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("no_such_scenario.xml") && Contains("cannot open"));
  }
}

TEST_CASE("every element path documented in docs/scenario.md is read from one of the example scenarios",
          "[io][scenario][docs]") {
  // The examples together use every documented element; reading them succeeds (tested above), and an
  // unknown element would have been refused, so documented == read.
  std::vector<pugi::xml_document> docs(5);
  const char* files[] = {"scenario_full.xml", "scenario_dp.xml", "scenario_moored.xml", "scenario_free.xml",
                         "scenario_minimal.xml"};
  for (int k = 0; k < 5; ++k) REQUIRE(docs[k].load_file(data(files[k]).c_str()));
  std::ifstream in(std::string(ICETANK_SOURCE_DIR) + "/docs/scenario.md");
  REQUIRE(in);
  std::size_t documented = 0;
  for (std::string line; std::getline(in, line);) {
    // Table rows: | `/scenario/...` | unit | default | range | meaning |
    if (line.rfind("| `/scenario", 0) != 0) continue;
    const std::string path = line.substr(3, line.find('`', 3) - 3);
    std::string xpath = path;
    if (const auto at = xpath.find('@'); at != std::string::npos) xpath.replace(at, 1, "/@");
    bool found = false;
    for (auto& d : docs) found = found || d.select_node(xpath.c_str());
    INFO(path);
    CHECK(found);
    ++documented;
  }
  CHECK(documented > 100);
}

TEST_CASE("the complete example in docs/scenario.md is the full test scenario", "[io][scenario][docs]") {
  std::ifstream doc_in(std::string(ICETANK_SOURCE_DIR) + "/docs/scenario.md");
  std::stringstream doc;
  doc << doc_in.rdbuf();
  std::ifstream full_in(data("scenario_full.xml"));
  std::stringstream full;
  full << full_in.rdbuf();
  CHECK_THAT(doc.str(), Contains(full.str().substr(full.str().find("<scenario>"))));
}

TEST_CASE("mesh and floe-file paths are resolved against the scenario's directory and load from there",
          "[io][scenario]") {
  const Scenario s = readScenarioFile(data("scenario_meshes.xml"));
  CHECK(s.scene.vessel.fluid_mesh_path == data("l_prism.obj"));
  CHECK(s.scene.vessel.scale == 2);
  const Scenario dp = readScenarioFile(data("scenario_dp.xml"));
  std::ifstream floes(dp.scene.ice_field.floe_file_path);
  CHECK(floes.good());
}

TEST_CASE("<solver_iterations> is the paper's fixed count: error control off, exclusive with a tolerance",
          "[io][scenario][solver]") {
  const Scenario d = readScenarioText("<scenario/>", "d.xml", ".", {});
  CHECK(d.simulation.solver_tolerance > 0);   // error control is the default
  const Scenario f =
      readScenarioText("<scenario><simulation><solver_iterations>7</solver_iterations></simulation></scenario>",
                       "f.xml", ".", {});
  CHECK(f.simulation.solver_max_iterations == 7);
  CHECK(f.simulation.solver_tolerance == 0);
  CHECK_THAT(scenarioError("<scenario><simulation><solver_iterations>7</solver_iterations>"
                           "<solver_tolerance>1e-3</solver_tolerance></simulation></scenario>",
                           {}),
             Contains("solver_iterations") && Contains("solver_tolerance"));
  CHECK_THAT(scenarioError("<scenario><simulation><solver>gauss</solver></simulation></scenario>", {}),
             Contains("/scenario/simulation/solver") && Contains("pgs") && Contains("apgd") && Contains("nncg"));
  CHECK(readScenarioText("<scenario><simulation><solver>nncg</solver></simulation></scenario>", "nncg.xml", ".")
            .simulation.solver == SimulationSettings::Solver::Nncg);
}
