// Ice crushing end to end (issue 5, Metrikin 2014 Sec. 5.2, 5.5.3 and the Sec. 5.2.2 / 7 limitation): whole
// simulation steps (broad and narrow phase, crushing constraint, PGS with the carriage joint, fracture) with
// the loads read from the step records.
//   - A vertical-sided box towed into level ice that cannot break is limited by crushing: every step's ice
//     load is gamma sigma_c w h (gamma of that step's stream, w the beam, h the thickness), so it lies in
//     [0.5, 1] sigma_c w h and averages 0.75 sigma_c w h. The paper's area model gives the 20 N d / h times
//     larger load instead. With fracture switched off the ice still crushes.
//   - A floe pushed against a sloping (downward-breaking cone) wall breaks in bending at the vertical load
//     where the wedge stress of PHYSICS.md §2 reaches sigma_f.
//   - <crushing_area_model> is read from the scenario and a wrong word names the file and the element.
#include <catch2/catch.hpp>

#include "io/scenario_reader.hpp"
#include "kernels/geometry/polygon.hpp"
#include "kernels/random.hpp"
#include "kernels/types/input_error.hpp"
#include "scenarios/step/simulation.hpp"
#include "tests/scenarios/no_output.hpp"
#include "kernels/math/constants.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace icetank;

namespace {


// ---- box in level ice ----
constexpr double kBeam_m = 4.0, kLength_m = 20.0, kIceH_m = 0.4, kSigmaC_Pa = 2e6, kSpeed_mps = 0.1;
constexpr double kBowStart_m = 50.0;
constexpr double kGap_m = 5e-4;   // the bow starts half of one step's travel (1 mm) short of the ice edge

// A 20 m x 4 m box at 1 m draft towed at 0.1 m/s along +x into a 40 m wide level-ice sheet, 0.4 m thick, that
// cannot break (sigma_f = 1e12 Pa: the radial-crack test of Sec. 5.5.1 never passes). The CoG is put on the
// waterline at midship so that the bow sits at x = position + L / 2.
Scenario boxInLevelIce(CrushingAreaModel model, bool fracture_on, double gap_m = kGap_m) {
  Scenario sc;
  sc.simulation.time_step_s = 0.01;
  sc.simulation.seed = 11;
  sc.scene.tank.length_m = 200;
  sc.scene.tank.width_m = 80;
  sc.scene.tank.depth_m = 20;
  sc.scene.vessel.present = true;
  sc.scene.vessel.builtin_hull = "box";
  sc.scene.vessel.builtin_parameters = {{"length_m", kLength_m}, {"beam_m", kBeam_m}, {"draft_m", 1.0}, {"depth_m", 2.0}};
  sc.scene.vessel.center_of_gravity_m = Eigen::Vector3d::Zero();
  sc.scene.vessel.initial_position_m = {kBowStart_m - 0.5 * kLength_m, 0, 0};
  sc.scene.ice.thickness_m.value = kIceH_m;
  sc.scene.ice.compressive_strength_Pa.value = kSigmaC_Pa;
  sc.scene.ice.flexural_strength_Pa.value = 1e12;
  sc.scene.ice.breakable = fracture_on;
  sc.scene.ice.crushing_area_model = model;
  sc.scene.ice_field.kind = IceFieldSpec::Kind::Level;
  sc.scene.ice_field.x_min_m = kBowStart_m + gap_m;
  sc.scene.ice_field.x_max_m = 90;
  sc.scene.ice_field.y_min_m = -20;
  sc.scene.ice_field.y_max_m = 20;
  sc.scene.type.kind = SimulationType::Kind::Towing;
  sc.scene.type.towing.speed_mps = kSpeed_mps;
  return sc;
}

struct StepLoad {
  std::int64_t step = 0;            // the step's number as the crushing constraint saw it (before increment)
  double load_N = 0;                // horizontal ice load on the hull, against the towing direction
  double penetration_m = 0;         // bow beyond the ice edge at the start of the step (plan view)
  std::int64_t contacts = 0;
};

// Runs `steps` steps and returns the steps with ice contact.
std::vector<StepLoad> runBox(const Scenario& sc, std::int64_t steps) {
  const double edge_m = sc.scene.ice_field.x_min_m;
  Simulation sim(sc, test::noOutput(steps));
  std::vector<StepLoad> out;
  for (std::int64_t k = 0; k < steps; ++k) {
    const double bow_m = sim.world().vesselBody()->position_m.x() + 0.5 * kLength_m;
    const std::int64_t step = sim.stepsDone();
    sim.step();
    const StepRecord& r = sim.lastRecord();
    if (r.vessel_contacts == 0) continue;
    out.push_back({step, -r.contact_force_N.x(), bow_m - edge_m, r.vessel_contacts});
  }
  return out;
}

// gamma of the level-ice sheet's crushing stream at `step` (kernels/random.hpp; key: crushingGammaKey).
double sheetGamma(const Scenario& sc, std::size_t sheet_body, std::int64_t step) {
  CounterRng rng(sc.simulation.seed, RandomStream::CrushingGamma, static_cast<std::uint64_t>(step),
                 (std::uint64_t(1) << 63) | sheet_body);
  return rng.uniform(0.5, 1.0);
}

std::size_t sheetBody(const Scenario& sc) {
  Simulation sim(sc, test::noOutput(1));
  REQUIRE(sim.world().level_ice.size() == 1);
  return sim.world().level_ice[0].body;
}

// ---- floe against a cone ----
// Sutherland–Hodgman clip of `subject` by the convex counter-clockwise polygon `clip`.
Polygon2 clipConvex(const Polygon2& subject, const Polygon2& clip) {
  Polygon2 out = subject;
  for (std::size_t e = 0; e < clip.size() && !out.empty(); ++e) {
    const Eigen::Vector2d a = clip[e], b = clip[(e + 1) % clip.size()];
    auto side = [&](const Eigen::Vector2d& p) { return (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x(); };
    Polygon2 in = out;
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Eigen::Vector2d& p = in[(i + in.size() - 1) % in.size()];
      const Eigen::Vector2d& q = in[i];
      const double sp = side(p), sq = side(q);
      if (sq >= 0) {
        if (sp < 0) out.push_back(p + sp / (sp - sq) * (q - p));
        out.push_back(q);
      } else if (sp >= 0) {
        out.push_back(p + sp / (sp - sq) * (q - p));
      }
    }
  }
  return out;
}

// PHYSICS.md §2, uniform pressure on the tip sector: S(alpha), t = alpha^(1/3).
double wedgeFactorS(double alpha) {
  const double t = std::cbrt(alpha);
  return std::exp(-(1.05081 * t * t - 0.20466 * t * t * t + 0.46221 * t * t * t * t));
}

}  // namespace

TEST_CASE("a vertical-sided box towed into unbreakable level ice carries gamma sigma_c w h, in [0.5, 1] sigma_c w h",
          "[scenarios][crushing]") {
  const Scenario sc = boxInLevelIce(CrushingAreaModel::Contact, true);
  const std::size_t sheet = sheetBody(sc);
  const std::vector<StepLoad> loads = runBox(sc, 220);
  const double full_N = kSigmaC_Pa * kBeam_m * kIceH_m;   // sigma_c w h: the bow face over the full thickness
  REQUIRE(loads.size() > 200);
  // The SAT contact normal stays the bow's (+x) while the penetration is below the thickness.
  REQUIRE(loads.back().penetration_m < 0.8 * kIceH_m);
  double mean = 0, mean_gamma = 0;
  for (const StepLoad& s : loads) {
    const double gamma = sheetGamma(sc, sheet, s.step);
    INFO("step " << s.step << ", penetration " << s.penetration_m << " m, load " << s.load_N << " N");
    // The carriage forces the hull on, so every contact sits at its crushing limit: the load is that step's
    // gamma sigma_c w h (the rigid response would be far larger), and so within [0.5, 1] sigma_c w h.
    CHECK(s.load_N == Approx(gamma * full_N).epsilon(1e-6));
    CHECK(s.load_N >= 0.5 * full_N * (1 - 1e-9));
    CHECK(s.load_N <= 1.0 * full_N * (1 + 1e-9));
    mean += s.load_N / full_N;
    mean_gamma += gamma;
  }
  mean /= static_cast<double>(loads.size());
  mean_gamma /= static_cast<double>(loads.size());
  // gamma ~ U[0.5, 1]: mean 0.75, standard deviation 0.5 / sqrt(12) = 0.144 per step, so the mean of > 200
  // independent draws lies within 0.04 (4 standard errors) of 0.75; the draws are seeded, so this is exact
  // for this run, and the mean load equals the mean drawn gamma.
  CHECK(mean == Approx(0.75).margin(0.04));
  CHECK(mean == Approx(mean_gamma).epsilon(1e-6));
}

TEST_CASE("the step where the bow reaches the ice edge exactly is limited like the others", "[scenarios][crushing]") {
  // A 1 mm gap is one step of travel: the narrow phase finds the touching contact (depth ~0) while the
  // overlap on the top-face plane has no area. Without the touching patch that contact would be rigid (about
  // 2.8 sigma_c w h here); with it the vertical wall carries gamma sigma_c w h from the first step.
  const Scenario sc = boxInLevelIce(CrushingAreaModel::Contact, true, kSpeed_mps * 0.01);
  const std::size_t sheet = sheetBody(sc);
  const std::vector<StepLoad> loads = runBox(sc, 6);
  REQUIRE(loads.size() >= 4);
  CHECK(std::abs(loads.front().penetration_m) < 1e-12);
  for (const StepLoad& s : loads) {
    INFO("step " << s.step << ", penetration " << s.penetration_m << " m");
    CHECK(s.load_N == Approx(sheetGamma(sc, sheet, s.step) * kSigmaC_Pa * kBeam_m * kIceH_m).epsilon(1e-6));
  }
}

TEST_CASE("the paper's area model lets the same wall carry 20 N d / h times the crushing load",
          "[scenarios][crushing]") {
  // Sec. 5.2.2: p_lim = dt gamma sigma_c A / max(0.05, n_z N) with n_z = 0 gives each of the N contacts
  // gamma sigma_c (w d) / 0.05, growing with the penetration d without bound: "the numerical model bypasses
  // the handling of ice crushing by vertically-sided vessels".
  const Scenario sc = boxInLevelIce(CrushingAreaModel::Paper, true);
  const std::size_t sheet = sheetBody(sc);
  const std::vector<StepLoad> loads = runBox(sc, 220);
  const double full_N = kSigmaC_Pa * kBeam_m * kIceH_m;
  REQUIRE(loads.size() > 200);
  std::size_t at_limit = 0;
  for (const StepLoad& s : loads) {
    const double gamma = sheetGamma(sc, sheet, s.step);
    const double paper_limit_N = static_cast<double>(s.contacts) * gamma * kSigmaC_Pa * kBeam_m * s.penetration_m / 0.05;
    INFO("step " << s.step << ", penetration " << s.penetration_m << " m, " << s.contacts << " contacts");
    CHECK(s.load_N <= paper_limit_N * (1 + 1e-6));
    at_limit += s.load_N >= paper_limit_N * (1 - 1e-6);
  }
  // The paper's limit rises past sigma_c w h once d > h / (20 N) (1.25 mm here) and keeps rising; the solver
  // reaches it in most steps (in the others the joint's push within 10 iterations is the smaller), and over
  // the last 50 steps (d = 0.17..0.22 m, 20 N d / h = 34..44) the load averages many times sigma_c w h,
  // where the contact model holds it at 0.75 sigma_c w h.
  INFO(at_limit << " of " << loads.size() << " steps at the paper's limit");
  CHECK(2 * at_limit > loads.size());
  double late_mean = 0;
  for (std::size_t k = loads.size() - 50; k < loads.size(); ++k) late_mean += loads[k].load_N / full_N / 50;
  INFO("mean load over the last 50 steps: " << late_mean << " sigma_c w h");
  CHECK(late_mean > 15.0);
}

TEST_CASE("with fracture switched off the ice still crushes: the load stays in [0.5, 1] sigma_c w h",
          "[scenarios][crushing]") {
  const Scenario sc = boxInLevelIce(CrushingAreaModel::Contact, false);
  const std::size_t sheet = sheetBody(sc);
  const std::vector<StepLoad> loads = runBox(sc, 80);
  const double full_N = kSigmaC_Pa * kBeam_m * kIceH_m;
  REQUIRE(loads.size() > 60);
  for (const StepLoad& s : loads) {
    INFO("step " << s.step);
    CHECK(s.load_N == Approx(sheetGamma(sc, sheet, s.step) * full_N).epsilon(1e-6));
  }
}

TEST_CASE("level ice pushed against a sloping cone wall breaks in bending at the PHYSICS.md §2 load",
          "[scenarios][crushing][bending]") {
  // A downward-breaking cone (45 deg wall, waterline radius 5 m, 32 facets turned so that a facet faces +x)
  // towed at 5 cm/s into level ice 0.3 m thick, sigma_f = 500 kPa. The sheet is static, so the hull's push is
  // not relieved by the ice moving away (a free floe of a few hundred tonnes is accelerated instead and
  // unloads): the patch load grows with the overlap until the edge breaks. The sheet is far longer than
  // S_k R_bending (no splitting), and it must break in bending once the vertical load P reaches
  // P* = sigma_f pi h^2 / (6 S(alpha)), alpha = R_load / l, R_load = sqrt(2 A / pi) (the N wedges of P / N
  // each cancel: sigma_max = 6 P S / (pi h^2)).
  const double r_w = 5.0, angle = 45.0 * kPi / 180, h = 0.3, sigma_f = 5e5, E = 5e9, nu = 0.3;
  const int segments = 32;
  const double yaw = kPi / segments;
  Scenario sc;
  sc.simulation.time_step_s = 0.01;
  sc.simulation.seed = 3;
  sc.scene.tank.length_m = 200;
  sc.scene.tank.width_m = 100;
  sc.scene.tank.depth_m = 30;
  sc.scene.vessel.present = true;
  sc.scene.vessel.builtin_hull = "cone";
  sc.scene.vessel.builtin_parameters = {{"waterline_radius_m", r_w}, {"cone_angle_deg", 45.0}, {"draft_m", 3.0},
                                        {"depth_m", 4.0}, {"segments", double(segments)}};
  sc.scene.vessel.center_of_gravity_m = Eigen::Vector3d::Zero();   // on the axis, at the waterline
  sc.scene.vessel.initial_position_m = {50.0, 0, 0};
  sc.scene.vessel.initial_rpy_rad = {0, 0, yaw};
  sc.scene.ice.thickness_m.value = h;
  sc.scene.ice.flexural_strength_Pa.value = sigma_f;
  sc.scene.ice.compressive_strength_Pa.value = 2e6;
  sc.scene.ice.youngs_modulus_Pa = E;
  sc.scene.ice.poisson_ratio = nu;
  // The sheet's edge is 0.75 mm (1.5 steps of travel) ahead of the facet at the ice's top face,
  // h (1 - rho_i / rho_w) above the waterline, where the cone's radius is larger by that height / tan(angle).
  const double top_z = h * (1 - sc.scene.ice.density_kgpm3 / sc.scene.fluid.density_kgpm3);
  const double edge_x = 50.0 + (r_w + top_z / std::tan(angle)) * std::cos(yaw) + 7.5e-4;
  sc.scene.ice_field.kind = IceFieldSpec::Kind::Level;
  sc.scene.ice_field.x_min_m = edge_x;
  sc.scene.ice_field.x_max_m = edge_x + 60;
  sc.scene.ice_field.y_min_m = -30;
  sc.scene.ice_field.y_max_m = 30;
  sc.scene.type.kind = SimulationType::Kind::Towing;
  sc.scene.type.towing.speed_mps = 0.05;
  Simulation sim(sc, test::noOutput(600));
  REQUIRE(sim.world().level_ice.size() == 1);

  const double rho_w = sc.scene.fluid.density_kgpm3, g = 9.81;
  const double D = E * h * h * h / (12 * (1 - nu * nu));
  const double l = std::pow(D / (rho_w * g), 0.25);
  // P* for the overlap of the cone's section at the ice's top face with the sheet (plan view).
  auto predictedLoad_N = [&]() {
    World& w = sim.world();
    const LevelIce& sheet = w.level_ice[0];
    const Eigen::Vector3d c = w.vesselBody()->position_m;   // the CoG is the waterline centre
    const double r = r_w + (sheet.top_z_m - c.z()) / std::tan(angle);
    Polygon2 section;
    for (int k = 0; k < segments; ++k) {
      const double t = yaw + 2 * kPi * k / segments;
      section.emplace_back(c.x() + r * std::cos(t), c.y() + r * std::sin(t));
    }
    const double A = std::abs(signedArea(clipConvex(sheet.outline_m, section)));
    if (!(A > 0)) return std::numeric_limits<double>::infinity();
    const double alpha = std::sqrt(2 * A / kPi) / l;
    return sigma_f * kPi * h * h / (6 * wedgeFactorS(alpha));
  };

  double previous_load_N = 0, previous_predicted_N = 0;
  bool broke = false;
  for (int k = 0; k < 600 && !broke; ++k) {
    const double predicted_N = predictedLoad_N();
    sim.step();
    const double load_N = sim.lastRecord().contact_force_N.z();   // the ice pushes the hull up by P
    if (sim.fractureEvents().empty()) {
      // Not broken yet: below the bending load (the overlap here is the patch's, up to rounding).
      if (load_N > 0) CHECK(load_N < predicted_N * (1 + 1e-6));
      previous_load_N = load_N;
      previous_predicted_N = predicted_N;
      continue;
    }
    broke = true;
    const FractureEvent& e = sim.fractureEvents().front();
    INFO("broke at t = " << e.time_s << " s with P = " << load_N << " N; predicted P* = " << predicted_N
                         << " N; one step earlier P = " << previous_load_N << " N of " << previous_predicted_N);
    CHECK(e.mode == FractureEvent::Mode::Bending);
    CHECK(sim.fractureEvents().size() == 1);
    // The first step whose load reaches P* breaks. The load is gamma C(A), gamma redrawn each step and the
    // capacity C growing by about 2 % per step at 5 cm/s, so the first draw that lifts it over P* does so by
    // a fraction of the gamma spread: here by 12 %.
    CHECK(load_N >= predicted_N * (1 - 1e-6));
    CHECK(load_N <= 1.25 * predicted_N);
    CHECK(e.level_ice == 0);
    CHECK(sim.world().floes.size() > 0);   // the broken wedges
  }
  CHECK(broke);
}

TEST_CASE("the crushing area model is read from <ice> and a wrong word names the file and the element",
          "[scenarios][crushing][io]") {
  const auto xml = [](const std::string& ice) { return "<scenario><scene><ice>" + ice + "</ice></scene></scenario>"; };
  CHECK(readScenarioText(xml(""), "case.xml", ".").scene.ice.crushing_area_model == CrushingAreaModel::Contact);
  CHECK(readScenarioText(xml("<crushing_area_model>paper</crushing_area_model>"), "case.xml", ".")
            .scene.ice.crushing_area_model == CrushingAreaModel::Paper);
  CHECK(readScenarioText(xml("<crushing_area_model>contact</crushing_area_model>"), "case.xml", ".")
            .scene.ice.crushing_area_model == CrushingAreaModel::Contact);
  CHECK(readScenarioText(xml(""), "case.xml", ".", {{"scene/ice/crushing_area_model", "paper"}})
            .scene.ice.crushing_area_model == CrushingAreaModel::Paper);
  try {
    readScenarioText(xml("<crushing_area_model>papr</crushing_area_model>"), "case.xml", ".");
    FAIL("an unknown crushing area model was accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("case.xml") != std::string::npos);
    CHECK(what.find("/scenario/scene/ice/crushing_area_model") != std::string::npos);
    CHECK(what.find("contact, paper") != std::string::npos);
  }
}
