// Scenario XML: every documented element lands in its Scenario field, overrides, and every kind of bad
// input gives an InputError naming the file, the element path and what is expected.
#include <catch2/catch.hpp>

#include "io/input_error.hpp"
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

TEST_CASE("an empty <scenario/> gives every default of io/scenario.hpp", "[io][scenario]") {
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
  CHECK(sim.solver_iterations == 25);
  CHECK(sim.solver_tolerance == 1e-6);
  CHECK(sim.seed == 42);
  CHECK(sim.friction == SimulationSettings::Friction::Pyramid);
  CHECK(sim.vessel_constraints == SimulationSettings::VesselConstraints::MassSplitting);
  CHECK(sim.split_impulse_beta0 == 0.6);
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
  const auto& o = s.output;
  CHECK(o.directory == "out/towing");
  CHECK(o.csv_file == "loads.csv");
  CHECK(o.hdf5_file.empty());   // <hdf5_file></hdf5_file>: no HDF5 output
  CHECK(o.digits == 8);
  CHECK(o.channels == std::vector<std::string>{"contact_load", "joint_load", "pose"});
  CHECK(o.snapshot_interval_steps == 50);
  CHECK(o.console_interval_steps == 100);
}

TEST_CASE("dynamic positioning, mooring lines, thrust and built-in hull parameters are read",
          "[io][scenario]") {
  const Scenario dp = readScenarioFile(data("scenario_dp.xml"));
  CHECK(dp.scene.vessel.builtin_hull == "ship");
  CHECK(dp.scene.vessel.builtin_parameters ==
        std::vector<std::pair<std::string, double>>{{"length_m", 90}, {"beam_m", 20}, {"draft_m", 8}});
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
