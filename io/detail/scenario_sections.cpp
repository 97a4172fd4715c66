// <simulation> and <output> sections, distributions and paths (io/detail/scenario_sections.hpp).
#include "io/detail/scenario_sections.hpp"

#include "io/output_directory.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace icetank::detail {

std::string resolvePath(const std::string& base_dir, const std::string& path) {
  if (path.empty()) return path;
  const std::filesystem::path p(path);
  if (p.is_absolute() || base_dir.empty() || base_dir == ".") return p.lexically_normal().string();
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

bool readDistribution(XmlElement& parent, const char* name, Distribution& d, Range range) {
  auto e = parent.child(name);
  if (!e) return false;
  std::string kind;
  if (!e->attrText("dist", kind)) {
    // A plain number: constant.
    parent.number(name, d.value, range);   // re-reads the element as a leaf (attributes would be rejected)
    d.kind = Distribution::Kind::Constant;
    d.spread = 0;
    d.min = -1e300;
    d.max = 1e300;
    return true;
  }
  if (e->hasOwnText()) e->fail("has both a number and dist=\"...\"; give one of them");
  Distribution out;
  const Range bounds = range;
  double lo = -1e300, hi = 1e300;
  const bool has_lo = e->attrNumber("min", lo, bounds);
  const bool has_hi = e->attrNumber("max", hi, bounds);
  const auto require = [&](const char* attr, double& v, Range r) {
    if (!e->attrNumber(attr, v, r)) e->failAt(std::string("@") + attr, "is required for dist=\"" + kind + "\"");
  };
  if (kind == "constant") {
    out.kind = Distribution::Kind::Constant;
    require("value", out.value, range);
  } else if (kind == "normal") {
    out.kind = Distribution::Kind::Normal;
    require("mean", out.value, range);
    require("std", out.spread, nonNegative());
    // A normal draw is unbounded: a quantity that must stay positive needs an explicit lower bound.
    if (std::isfinite(range.lo) && !has_lo)
      e->failAt("@min", "is required for dist=\"normal\" of a quantity that must be " + range.describe() +
                            " (a normal draw can fall below it)");
  } else if (kind == "lognormal") {
    out.kind = Distribution::Kind::LogNormal;
    require("median", out.value, positive());
    require("sigma", out.spread, nonNegative());
  } else if (kind == "uniform") {
    out.kind = Distribution::Kind::Uniform;
    if (!has_lo || !has_hi) e->fail("dist=\"uniform\" needs both min and max");
    out.value = 0.5 * (lo + hi);
    out.spread = 0.5 * (hi - lo);
  } else {
    e->failAt("@dist", "'" + kind + "' is not accepted; expected one of constant, normal, lognormal, uniform");
  }
  if (lo > hi) e->fail("min > max; expected min <= max");
  if (kind != "uniform" && (out.value < lo || out.value > hi))
    e->fail("the central value lies outside [min, max]; expected min <= value <= max");
  out.min = lo;
  out.max = hi;
  e->finish();
  d = out;
  return true;
}

namespace {
// duration_s / time_step_s rounded, checked before it is converted: a quotient beyond the int64 range (a
// time step of 4.9e-324 s gives infinity) would otherwise convert to garbage, and it did turn into 1 step.
std::int64_t stepsForDuration(const XmlElement& e, double duration_s, double time_step_s) {
  const double steps = std::round(duration_s / time_step_s);
  if (!(steps <= static_cast<double>(kMaxSteps))) {
    std::ostringstream s;
    s.precision(6);
    s << "duration_s / time_step_s = " << duration_s << " s / " << time_step_s << " s = " << duration_s / time_step_s
      << " steps, more than the limit of " << kMaxSteps << " steps; expected a shorter duration_s or a longer "
      << "time_step_s (docs/scenario.md, run length)";
    e.failAt("duration_s", s.str());
  }
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(steps));   // a duration under half a step: 1 step
}
}  // namespace

void readSimulationSection(XmlElement& e, SimulationSettings& s) {
  e.integer("threads", s.threads, closed(0, kMaxThreads));
  e.number("time_step_s", s.time_step_s, positive());
  const bool has_steps = e.integer("steps", s.steps, closed(1, static_cast<double>(kMaxSteps)));
  double duration_s = 0;
  if (e.number("duration_s", duration_s, positive())) {
    if (has_steps) e.failAt("duration_s", "is given together with <steps>; expected one of them");
    s.steps = stepsForDuration(e, duration_s, s.time_step_s);
  }
  using S = SimulationSettings::Solver;
  e.word("solver", s.solver, {{"pgs", S::Pgs}, {"apgd", S::Apgd}, {"nncg", S::Nncg}});
  const bool has_tolerance = e.number("solver_tolerance", s.solver_tolerance, closed(0, 1));
  e.number("solver_hull_tolerance", s.solver_hull_tolerance, closed(0, 1));
  e.integer("solver_max_iterations", s.solver_max_iterations, closed(1, 100000));
  int fixed_iterations = 0;
  if (e.integer("solver_iterations", fixed_iterations, closed(1, 100000))) {
    // The paper's fixed count: error control off.
    if (has_tolerance) e.failAt("solver_iterations", "is given together with <solver_tolerance>; expected one of them");
    s.solver_max_iterations = fixed_iterations;
    s.solver_tolerance = 0;
  }
  e.number("solver_reference_speed_mps", s.solver_reference_speed_mps, closed(0, 1e3));
  e.integer("split_impulse_iterations", s.split_impulse_iterations, closed(0, 100000));
  e.unsignedInteger("seed", s.seed);
  using F = SimulationSettings::Friction;
  e.word("friction", s.friction, {{"isotropic", F::Isotropic}, {"pyramid", F::Pyramid}});
  using V = SimulationSettings::VesselConstraints;
  e.word("vessel_constraints", s.vessel_constraints, {{"sequential", V::Sequential}, {"mass_splitting", V::MassSplitting}});
  e.number("split_impulse_beta0", s.split_impulse_beta0, closed(0, 1));
  // Broad-phase tuning (docs/scenario.md): finer than 64 cells per extent only adds rows to every query; a
  // big-floe factor under 2 would send a large share of an ordinary field to the brute-force big-floe set.
  e.integer("broad_phase_cells_per_extent", s.broad_phase_cells_per_extent, closed(1, 64));
  e.number("broad_phase_big_floe_factor", s.broad_phase_big_floe_factor, closed(2, 1000));
  using C = SimulationSettings::CellTable;
  e.word("broad_phase_cell_table", s.broad_phase_cell_table, {{"auto", C::Auto}, {"sorted", C::Sorted}});
  // Past a tenth of the floe size the enlarged boxes reach their neighbours' neighbours: only more pairs.
  e.number("broad_phase_margin_per_extent", s.broad_phase_margin_per_extent, closed(0, 0.1));
  e.finish();
}

void readOutputSection(XmlElement& e, OutputSettings& s) {
  if (e.text("directory", s.directory))
    if (const std::string problem = outputDirectoryProblem(s.directory); !problem.empty()) e.failAt("directory", problem);
  e.text("csv_file", s.csv_file);
  e.text("hdf5_file", s.hdf5_file);
  e.integer("digits", s.digits, closed(1, 17));
  std::string channels;
  if (e.text("channels", channels)) {
    static const char* known[] = {"contact_load", "joint_load", "hull_load", "thrust", "pose", "velocity", "rpy_rates"};
    s.channels.clear();
    std::istringstream in(channels);
    for (std::string w; in >> w;) {
      bool ok = false;
      for (const char* k : known) ok = ok || w == k;
      if (!ok)
        e.failAt("channels", "'" + w + "' is not a channel; expected words from: contact_load joint_load hull_load "
                                       "thrust pose velocity rpy_rates");
      s.channels.push_back(w);
    }
  }
  e.integer("snapshot_interval_steps", s.snapshot_interval_steps, atLeast(0));
  e.integer("console_interval_steps", s.console_interval_steps, atLeast(0));
  e.boolean("vessel_contacts_every_step", s.vessel_contacts_every_step);
  if (e.text("checkpoint_file", s.checkpoint_file) && s.checkpoint_file.find('/') != std::string::npos)
    e.failAt("checkpoint_file", "a file name inside the output folder is expected, without '/'");
  e.number("checkpoint_interval_wall_s", s.checkpoint_interval_wall_s, closed(0, 1e9));
  e.number("checkpoint_interval_sim_s", s.checkpoint_interval_sim_s, closed(0, 1e12));
  e.finish();
}

}  // namespace icetank::detail
