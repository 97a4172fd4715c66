// Cross-field rules of a scenario (io/scenario_reader.hpp, validateScenario): the combinations that parse
// value by value but cannot run. Each names the element a user would change.
#include "kernels/types/input_error.hpp"
#include "io/scenario_reader.hpp"

#include <cmath>

namespace icetank {

namespace {

void validateVessel(const Scenario& sc, const std::string& file) {
  const VesselSpec& v = sc.scene.vessel;
  const std::string p = "/scenario/scene/vessel";
  if (!v.present) return;
  const bool files = !v.fluid_mesh_path.empty() || !v.collision_mesh_path.empty();
  if (!v.builtin_hull.empty() && files)
    throw InputError(file, p + "/builtin_hull", "is given together with mesh files; expected either <builtin_hull> "
                                                "or <fluid_mesh> and <collision_mesh>");
  if (v.builtin_hull.empty()) {
    if (!files)
      throw InputError(file, p, "the vessel has no hull; expected <fluid_mesh> and <collision_mesh> (OBJ files) or "
                                "<builtin_hull type=\"...\"/>");
    if (v.fluid_mesh_path.empty())
      throw InputError(file, p + "/fluid_mesh", "is required with <collision_mesh>; expected a closed OBJ mesh");
    if (v.collision_mesh_path.empty())
      throw InputError(file, p + "/collision_mesh", "is required with <fluid_mesh>; expected an OBJ file of convex pieces");
  }
  const TankSpec& t = sc.scene.tank;
  const Eigen::Vector3d& x = v.initial_position_m;
  if (x.x() < 0 || x.x() > t.length_m || x.y() < -t.width_m / 2 || x.y() > t.width_m / 2)
    throw InputError(file, p + "/initial_position_m",
                     "(" + messageNumber(x.x()) + ", " + messageNumber(x.y()) +
                         ") is outside the tank; expected 0 <= x <= " + messageNumber(t.length_m) +
                         " and |y| <= " + messageNumber(t.width_m / 2));
  // A vessel more than a tank depth above or below the water is a typo (and 1e308 overflows every load).
  if (!(std::abs(x.z()) <= t.depth_m))
    throw InputError(file, p + "/initial_position_m@z",
                     messageNumber(x.z()) + " m is more than the tank depth " + messageNumber(t.depth_m) +
                         " m from the water surface; expected |z| <= " + messageNumber(t.depth_m));
}

void validateType(const Scenario& sc, const std::string& file) {
  using K = SimulationType::Kind;
  const SimulationType& t = sc.scene.type;
  const std::string p = "/scenario/scene/simulation_type";
  const bool vessel = sc.scene.vessel.present;
  const char* names[] = {"free_running", "towing", "dp", "moored", "fixed"};
  if (t.kind != K::FreeRunning && !vessel)
    throw InputError(file, p + "@kind", std::string("kind=\"") + names[static_cast<int>(t.kind)] +
                                            "\" needs a <vessel> in <scene>");
  if (t.kind == K::FreeRunning && !vessel && (!t.thrust_force_N.isZero() || !t.thrust_torque_Nm.isZero()))
    throw InputError(file, p + "/thrust_force_N", "a thrust is given but the scene has no <vessel>");
  if (t.kind == K::Towing && !(t.towing.speed_mps > 0))
    throw InputError(file, p + "/towing/speed_mps", "towing needs a carriage speed > 0 [m/s]");
  if (t.kind == K::Dp && t.dp.kp.isZero() && t.dp.ki.isZero() && t.dp.kd.isZero())
    throw InputError(file, p + "/dp", "dynamic positioning needs at least one gain > 0 in <kp>, <ki> or <kd>");
  if (t.kind == K::Moored && t.mooring.empty())
    throw InputError(file, p + "/mooring", "kind=\"moored\" needs at least one <line>");
}

void validateField(const Scenario& sc, const std::string& file) {
  using K = IceFieldSpec::Kind;
  const IceFieldSpec& f = sc.scene.ice_field;
  const TankSpec& t = sc.scene.tank;
  const std::string p = "/scenario/scene/ice_field";
  if (f.kind != K::File && !f.floe_file_path.empty())
    throw InputError(file, p + "/floe_file", "is only read for kind=\"file\"");
  if (f.kind == K::File && f.floe_file_path.empty())
    throw InputError(file, p + "/floe_file", "is required for kind=\"file\"; expected the path of a floe file");
  if (f.kind == K::None || f.kind == K::File) return;
  if (!(f.x_min_m < f.x_max_m))
    throw InputError(file, p + "/x_max_m",
                     "x_max_m = " + messageNumber(f.x_max_m) + " <= x_min_m = " + messageNumber(f.x_min_m) +
                         "; expected x_min_m < x_max_m");
  if (!(f.y_min_m < f.y_max_m))
    throw InputError(file, p + "/y_max_m",
                     "y_max_m = " + messageNumber(f.y_max_m) + " <= y_min_m = " + messageNumber(f.y_min_m) +
                         "; expected y_min_m < y_max_m");
  if (f.x_min_m < 0 || f.x_max_m > t.length_m || f.y_min_m < -t.width_m / 2 || f.y_max_m > t.width_m / 2)
    throw InputError(file, p,
                     "the field region [" + messageNumber(f.x_min_m) + ", " + messageNumber(f.x_max_m) + "] x [" +
                         messageNumber(f.y_min_m) + ", " + messageNumber(f.y_max_m) +
                         "] is outside the tank; expected it inside [0, " + messageNumber(t.length_m) + "] x [" +
                         messageNumber(-t.width_m / 2) + ", " + messageNumber(t.width_m / 2) + "]");
  if (f.kind != K::Level) {
    if (f.d_min_m > f.d_max_m)
      throw InputError(file, p + "/d_min_m",
                       "d_min_m = " + messageNumber(f.d_min_m) + " > d_max_m = " + messageNumber(f.d_max_m) +
                           "; expected d_min_m <= d_max_m");
    if (!(f.concentration > 0))
      throw InputError(file, p + "/concentration", "is 0; a broken-ice field needs a concentration in (0, 1]");
  }
}

void validateContact(const Scenario& sc, const std::string& file) {
  const char* names[3] = {"ice_ice", "ice_structure", "ice_boundary"};
  for (int k = 0; k < 3; ++k) {
    const ContactProperties& c = sc.scene.contact[k];
    if (c.kinetic_friction > c.static_friction)
      throw InputError(file, std::string("/scenario/scene/contact/") + names[k] + "/kinetic_friction",
                       messageNumber(c.kinetic_friction) + " > static_friction " + messageNumber(c.static_friction) +
                           "; expected kinetic_friction <= static_friction");
  }
}

}  // namespace

void validateScenario(const Scenario& scenario, const std::string& source_name) {
  validateVessel(scenario, source_name);
  validateType(scenario, source_name);
  validateField(scenario, source_name);
  validateContact(scenario, source_name);
}

}  // namespace icetank
