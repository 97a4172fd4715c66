// The <scene> section (io/detail/scenario_sections.hpp): vessel, tank, gravity, ice, fluid, contact table,
// ice field and simulation type, element names as in docs/scenario.md.
#include "io/detail/scenario_sections.hpp"

#include "kernels/mass_properties.hpp"

namespace icetank::detail {

namespace {

void readVessel(XmlElement& e, VesselSpec& v, const std::string& base_dir) {
  v.present = true;
  if (e.text("fluid_mesh", v.fluid_mesh_path)) v.fluid_mesh_path = resolvePath(base_dir, v.fluid_mesh_path);
  if (e.text("collision_mesh", v.collision_mesh_path))
    v.collision_mesh_path = resolvePath(base_dir, v.collision_mesh_path);
  if (auto h = e.child("builtin_hull")) {
    if (!h->attrText("type", v.builtin_hull) || v.builtin_hull.empty())
      h->failAt("@type", "is required; expected one of box, ship, wigley, cylinder, cone");
    h->attrWord("type", v.builtin_hull, {{"box", std::string("box")}, {"ship", std::string("ship")},
                                         {"wigley", std::string("wigley")}, {"cylinder", std::string("cylinder")},
                                         {"cone", std::string("cone")}});
    // The hull parameters (length_m, beam_m, n_segments, ...) are checked by name by the hull generator
    // (scenarios/scene/hulls.hpp, makeHullByName); here they must be numbers.
    v.builtin_parameters = h->remainingNumericAttributes(anyValue());
    h->finish();
  }
  e.number("scale", v.scale, positive());
  e.number("mass_kg", v.mass_kg, nonNegative());
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();
  if (e.vector3("center_of_gravity_m", cog, anyValue())) v.center_of_gravity_m = cog;
  if (auto t = e.child("inertia_kgm2")) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    const char* diag[] = {"xx", "yy", "zz"};
    for (int k = 0; k < 3; ++k)
      if (!t->attrNumber(diag[k], m(k, k), positive()))
        t->failAt(std::string("@") + diag[k], "is required; expected the moments xx, yy, zz > 0 [kg m^2]");
    t->attrNumber("xy", m(0, 1), anyValue());
    t->attrNumber("xz", m(0, 2), anyValue());
    t->attrNumber("yz", m(1, 2), anyValue());
    m(1, 0) = m(0, 1);
    m(2, 0) = m(0, 2);
    m(2, 1) = m(1, 2);
    const std::string problem = inertiaTensorProblem(m);
    if (!problem.empty()) t->fail(problem + "; expected a physical inertia tensor about the centre of gravity");
    t->finish();
    v.inertia_kgm2 = m;
  }
  e.vector3("initial_position_m", v.initial_position_m, anyValue());
  e.vector3("initial_rpy_rad", v.initial_rpy_rad, closed(-7, 7), "roll", "pitch", "yaw");
  e.vector3("initial_velocity_mps", v.initial_velocity_mps, anyValue());
  e.vector3("initial_angular_velocity_radps", v.initial_angular_velocity_radps, anyValue());
  e.finish();
}

void readTank(XmlElement& e, TankSpec& t) {
  e.number("length_m", t.length_m, positive());
  e.number("width_m", t.width_m, positive());
  e.number("depth_m", t.depth_m, positive());
  e.boolean("walls", t.walls);
  e.finish();
}

void readIce(XmlElement& e, IceProperties& i) {
  e.number("density_kgpm3", i.density_kgpm3, positive());
  readDistribution(e, "thickness_m", i.thickness_m, positive());
  readDistribution(e, "flexural_strength_Pa", i.flexural_strength_Pa, positive());
  readDistribution(e, "compressive_strength_Pa", i.compressive_strength_Pa, positive());
  e.number("youngs_modulus_Pa", i.youngs_modulus_Pa, positive());
  e.number("poisson_ratio", i.poisson_ratio, Range{0, 0.5, false, true});
  e.boolean("breakable", i.breakable);
  e.number("breakable_length_ratio", i.breakable_length_ratio, positive());
  e.number("split_length_factor", i.split_length_factor, positive());
  e.number("narrowness_ratio", i.narrowness_ratio, atLeast(1));
  e.number("geometric_scale", i.geometric_scale, positive());
  e.word("crushing_area_model", i.crushing_area_model,
         {{"contact", CrushingAreaModel::Contact}, {"paper", CrushingAreaModel::Paper}});
  e.finish();
}

void readFluid(XmlElement& e, FluidProperties& f) {
  e.number("density_kgpm3", f.density_kgpm3, positive());
  e.number("form_drag_coefficient", f.form_drag_coefficient, nonNegative());
  e.number("skin_drag_coefficient", f.skin_drag_coefficient, nonNegative());
  e.number("angular_drag_coefficient", f.angular_drag_coefficient, nonNegative());
  e.word("angular_drag_model", f.angular_drag_model,
         {{"catto", AngularDragModel::Catto}, {"viscous", AngularDragModel::Viscous}});
  e.vector3("current_mps", f.current_mps, anyValue());
  e.number("current_turn_rate_radps", f.current_turn_rate_radps, anyValue());
  e.vector3("ice_initial_velocity_mps", f.ice_initial_velocity_mps, anyValue());
  e.finish();
}

void readContact(XmlElement& e, ContactProperties (&c)[3]) {
  const char* names[3] = {"ice_ice", "ice_structure", "ice_boundary"};
  for (int k = 0; k < 3; ++k) {
    auto p = e.child(names[k]);
    if (!p) continue;
    p->number("static_friction", c[k].static_friction, nonNegative());
    p->number("kinetic_friction", c[k].kinetic_friction, nonNegative());
    p->number("restitution", c[k].restitution, closed(0, 1));
    p->finish();
  }
  e.finish();
}

void readIceField(XmlElement& e, IceFieldSpec& f, const std::string& base_dir) {
  using K = IceFieldSpec::Kind;
  if (!e.attrWord("kind", f.kind,
                  {{"none", K::None}, {"level", K::Level}, {"random", K::Random}, {"grid", K::Grid},
                   {"size_distributed", K::SizeDistributed}, {"dense", K::Dense}, {"file", K::File}}))
    e.failAt("@kind", "is required; expected one of none, level, random, grid, size_distributed, dense, file");
  e.number("x_min_m", f.x_min_m, anyValue());
  e.number("x_max_m", f.x_max_m, anyValue());
  e.number("y_min_m", f.y_min_m, anyValue());
  e.number("y_max_m", f.y_max_m, anyValue());
  e.number("concentration", f.concentration, closed(0, 1));
  e.unsignedInteger("seed", f.seed);
  using S = IceFieldSpec::Shape;
  e.word("shape", f.shape, {{"rectangular", S::Rectangular}, {"polygonal", S::Polygonal}});
  e.number("d_min_m", f.d_min_m, positive());
  e.number("d_max_m", f.d_max_m, positive());
  e.integer("n_size", f.n_size, atLeast(1));
  e.number("d_lim", f.d_lim, atLeast(1));
  e.integer("n_ver", f.n_ver, atLeast(3));
  e.number("t_m", f.t_m, positive());
  e.integer("n_fails", f.n_fails, atLeast(1));
  e.number("j_pos", f.j_pos, nonNegative());
  e.number("j_rot", f.j_rot, nonNegative());
  e.integer("n_expand", f.n_expand, atLeast(0));
  e.integer("n_trials", f.n_trials, atLeast(1));
  e.number("margin_b_m", f.margin_b_m, nonNegative());
  e.number("grid_jitter", f.grid_jitter, Range{0, 0.5, false, true});
  using L = IceFieldSpec::SizeLaw;
  e.word("size_law", f.size_law, {{"power_law", L::PowerLaw}, {"lognormal", L::LogNormal}});
  e.number("size_exponent", f.size_exponent, positive());
  e.number("size_median_m", f.size_median_m, positive());
  e.number("size_sigma", f.size_sigma, nonNegative());
  e.number("level_thickness_slope", f.level_thickness_slope, anyValue());
  if (e.text("floe_file", f.floe_file_path)) {
    if (f.floe_file_path.empty()) e.failAt("floe_file", "is empty; expected the path of a floe file");
    f.floe_file_path = resolvePath(base_dir, f.floe_file_path);
  }
  e.finish();
}

void readSimulationType(XmlElement& e, SimulationType& t) {
  using K = SimulationType::Kind;
  if (!e.attrWord("kind", t.kind,
                  {{"free_running", K::FreeRunning}, {"towing", K::Towing}, {"dp", K::Dp}, {"moored", K::Moored},
                   {"fixed", K::Fixed}}))
    e.failAt("@kind", "is required; expected one of free_running, towing, dp, moored, fixed");
  const bool thrust_f = e.vector3("thrust_force_N", t.thrust_force_N, anyValue());
  const bool thrust_t = e.vector3("thrust_torque_Nm", t.thrust_torque_Nm, anyValue());
  if ((thrust_f || thrust_t) && t.kind != K::FreeRunning)
    e.failAt(thrust_f ? "thrust_force_N" : "thrust_torque_Nm", "is only read for kind=\"free_running\"");
  if (auto w = e.child("towing")) {
    if (t.kind != K::Towing) w->fail("is only read for kind=\"towing\"");
    if (!w->number("speed_mps", t.towing.speed_mps, positive()))
      w->failAt("speed_mps", "is required for towing; expected the carriage speed > 0 [m/s]");
    w->number("distance_m", t.towing.distance_m, positive());
    w->number("stop_time_s", t.towing.stop_time_s, nonNegative());
    double h = 0;
    if (w->number("joint_height_m", h, anyValue())) t.towing.joint_height_m = h;
    w->number("carriage_height_m", t.towing.carriage_height_m, nonNegative());
    w->finish();
  }
  if (auto d = e.child("dp")) {
    if (t.kind != K::Dp) d->fail("is only read for kind=\"dp\"");
    d->vector3("setpoint", t.dp.setpoint, anyValue(), "x_m", "y_m", "heading_rad");
    d->vector3("kp", t.dp.kp, nonNegative(), "surge", "sway", "yaw");
    d->vector3("ki", t.dp.ki, nonNegative(), "surge", "sway", "yaw");
    d->vector3("kd", t.dp.kd, nonNegative(), "surge", "sway", "yaw");
    d->vector3("max_thrust", t.dp.max_thrust, positive(), "surge_N", "sway_N", "yaw_Nm");
    d->number("reference_filter_period_s", t.dp.reference_filter_period_s, positive());
    d->finish();
  }
  if (auto m = e.child("mooring")) {
    if (t.kind != K::Moored) m->fail("is only read for kind=\"moored\"");
    for (auto& l : m->children("line")) {
      MooringLine line;
      l.vector3("anchor_m", line.anchor_m, anyValue());
      l.vector3("fairlead_body_m", line.fairlead_body_m, anyValue());
      l.number("stiffness_Npm", line.stiffness_Npm, nonNegative());
      l.number("pretension_N", line.pretension_N, nonNegative());
      using M = MooringLine::Model;
      l.word("model", line.model, {{"linear_spring", M::LinearSpring}, {"catenary", M::Catenary}});
      l.number("weight_per_length_Npm", line.weight_per_length_Npm, nonNegative());
      l.number("length_m", line.length_m, nonNegative());
      if (line.model == M::LinearSpring && !(line.stiffness_Npm > 0))
        l.failAt("stiffness_Npm", "is required for model linear_spring; expected a stiffness > 0 [N/m]");
      if (line.model == M::Catenary && !(line.weight_per_length_Npm > 0 && line.length_m > 0))
        l.fail("model catenary needs <weight_per_length_Npm> > 0 and <length_m> > 0");
      l.finish();
      t.mooring.push_back(line);
    }
    m->finish();
  }
  e.finish();
}

void readFullScale(XmlElement& e, FullScaleSpec& f) {
  double lambda = 0;
  if (e.number("lambda", lambda, closed(1e-6, 1e6))) f.lambda = lambda;
  e.number("water_density_kgpm3", f.water_density_kgpm3, closed(1, 1e5));
  e.finish();
}

}  // namespace

void readSceneSection(XmlElement& e, SceneSettings& s, const std::string& base_dir) {
  if (auto v = e.child("vessel")) readVessel(*v, s.vessel, base_dir);
  if (auto t = e.child("tank")) readTank(*t, s.tank);
  e.vector3("gravity_mps2", s.gravity_mps2, anyValue());
  if (auto i = e.child("ice")) readIce(*i, s.ice);
  if (auto f = e.child("fluid")) readFluid(*f, s.fluid);
  if (auto c = e.child("contact")) readContact(*c, s.contact);
  if (auto f = e.child("ice_field")) readIceField(*f, s.ice_field, base_dir);
  if (auto t = e.child("simulation_type")) readSimulationType(*t, s.type);
  if (auto f = e.child("full_scale")) readFullScale(*f, s.full_scale);
  e.finish();
}

}  // namespace icetank::detail
