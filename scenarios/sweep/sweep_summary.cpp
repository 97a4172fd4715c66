// Sweep summary writer (sweep_summary.hpp): statistics per run from its result.h5, then one HDF5 file and one
// CSV file with a row per run.
#include "scenarios/sweep/sweep_summary.hpp"

#include "io/hdf5_file.hpp"
#include "io/result_reader.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/sweep/run_task.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

namespace icetank {

namespace fs = std::filesystem;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kComponents[4] = {"x", "y", "z", "magnitude"};
const char* const kStatNames[4] = {"mean", "std", "max", "percentile"};

// A hull-load channel of the summary: the result dataset and, per run, 4 stats x 4 components.
struct Channel {
  std::string name;                 // "contact_force_N"
  std::vector<double> stats;        // [run][stat][component]
};

std::string csvQuoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += "\"\"";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "\"";
}

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Stats of the three components and the magnitude of a rows x 3 series into out[stat * 4 + component].
void vectorStats(const Series& s, double percentile, double* out) {
  std::vector<double> comp(s.rows), mag(s.rows);
  for (int c = 0; c < 4; ++c) {
    for (std::uint64_t r = 0; r < s.rows; ++r) {
      if (c < 3) comp[r] = s.at(r, static_cast<std::uint64_t>(c));
      else mag[r] = std::sqrt(s.at(r, 0) * s.at(r, 0) + s.at(r, 1) * s.at(r, 1) + s.at(r, 2) * s.at(r, 2));
    }
    const SweepComponentStats st = sweepComponentStats(c < 3 ? comp : mag, percentile);
    out[0 * 4 + c] = st.mean;
    out[1 * 4 + c] = st.std_dev;
    out[2 * 4 + c] = st.max_abs;
    out[3 * 4 + c] = st.percentile_abs;
  }
}

std::string datasetName(const std::string& parameter_name) {
  std::string s = parameter_name;
  std::replace(s.begin(), s.end(), '/', '.');
  return s;
}

}  // namespace

double sweepPercentile(std::vector<double> values, double percentile) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1) * std::clamp(percentile, 0.0, 100.0) / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= values.size()) return values.back();
  return values[lo] + (h - static_cast<double>(lo)) * (values[lo + 1] - values[lo]);
}

SweepComponentStats sweepComponentStats(const std::vector<double>& values, double percentile) {
  SweepComponentStats st;
  if (values.empty()) return {kNaN, kNaN, kNaN, kNaN};
  double sum = 0;
  for (double v : values) sum += v;   // in row order: the same bits wherever the run was executed
  st.mean = sum / static_cast<double>(values.size());
  double sq = 0;
  std::vector<double> abs_values(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    sq += (values[i] - st.mean) * (values[i] - st.mean);
    abs_values[i] = std::fabs(values[i]);
    st.max_abs = std::max(st.max_abs, abs_values[i]);
  }
  st.std_dev = std::sqrt(sq / static_cast<double>(values.size()));
  st.percentile_abs = sweepPercentile(std::move(abs_values), percentile);
  return st;
}

SweepDpStats sweepDpStats(const std::vector<double>& thrust_force_N, const std::vector<double>& thrust_torque_Nm,
                          const std::vector<double>& position_m, const std::vector<double>& rpy_rad,
                          const double setpoint[3], const double max_thrust[3]) {
  SweepDpStats st;
  const std::size_t rows = std::min({thrust_force_N.size(), thrust_torque_Nm.size(), position_m.size(), rpy_rad.size()}) / 3;
  double peak[3] = {0, 0, 0};
  for (std::size_t r = 0; r < rows; ++r) {
    const double yaw = rpy_rad[3 * r + 2];
    const double fx = thrust_force_N[3 * r], fy = thrust_force_N[3 * r + 1];
    // World thrust into the vessel's surge/sway axes (the limits of the DP controller are per vessel DOF).
    const double surge = std::cos(yaw) * fx + std::sin(yaw) * fy, sway = -std::sin(yaw) * fx + std::cos(yaw) * fy;
    peak[0] = std::max(peak[0], std::fabs(surge));
    peak[1] = std::max(peak[1], std::fabs(sway));
    peak[2] = std::max(peak[2], std::fabs(thrust_torque_Nm[3 * r + 2]));
    const double dx = position_m[3 * r] - setpoint[0], dy = position_m[3 * r + 1] - setpoint[1];
    st.max_position_error_m = std::max(st.max_position_error_m, std::sqrt(dx * dx + dy * dy));
    const double dpsi = std::remainder(yaw - setpoint[2], 2 * M_PI);
    st.max_heading_error_rad = std::max(st.max_heading_error_rad, std::fabs(dpsi));
  }
  for (int k = 0; k < 3; ++k) st.thrust_utilisation[k] = max_thrust[k] > 0 && max_thrust[k] < 1e299 ? peak[k] / max_thrust[k] : kNaN;
  return st;
}

SweepSummaryCounts writeSweepSummary(const SweepPlan& plan, const std::string& out_dir) {
  const SweepDescription& d = plan.description;
  const std::size_t R = plan.runs.size();
  SweepSummaryCounts counts;
  // Scenarios of the runs (nullopt-like: kind None for rejected ones) decide which channels exist.
  std::vector<Scenario> scenarios(R);
  std::vector<bool> readable(R, false);
  bool any_joint = false, any_dp = false;
  std::uint64_t base_seed = 0;
  try {
    SweepRun base_run;
    base_run.overrides.clear();
    base_seed = loadSweepRunScenario(d, base_run).simulation.seed;
  } catch (const std::exception&) {
  }
  for (std::size_t i = 0; i < R; ++i) {
    try {
      scenarios[i] = loadSweepRunScenario(d, plan.runs[i]);
      readable[i] = true;
    } catch (const std::exception&) {
      continue;
    }
    const auto kind = scenarios[i].scene.type.kind;
    any_joint |= kind == SimulationType::Kind::Towing || kind == SimulationType::Kind::Fixed;
    any_dp |= kind == SimulationType::Kind::Dp;
  }
  std::vector<Channel> channels{{"contact_force_N", {}}};
  if (any_joint) channels.push_back({"joint_force_N", {}});
  for (auto& c : channels) c.stats.assign(R * 16, kNaN);
  std::vector<std::int64_t> index(R), status(R);
  std::vector<std::uint64_t> seed(R);
  std::vector<double> wall(R), steps(R, kNaN), utilisation(R * 3, kNaN), pos_err(R, kNaN), head_err(R, kNaN);
  std::vector<std::string> errors(R);
  for (std::size_t i = 0; i < R; ++i) {
    const SweepRun& run = plan.runs[i];
    index[i] = run.index;
    seed[i] = run.seed_overridden ? run.seed : (readable[i] ? scenarios[i].simulation.seed : base_seed);
    SweepRunOutcome o = readSweepRunOutcome(out_dir, run.index);
    wall[i] = o.wall_time_s;
    status[i] = o.ok ? 0 : (o.error == "not run" ? 2 : 1);
    errors[i] = o.ok ? "" : o.error;
    if (o.ok) {
      try {
        const fs::path h5 = fs::path(sweepRunDirectory(out_dir, run.index)) /
                            (readable[i] && !scenarios[i].output.hdf5_file.empty() ? scenarios[i].output.hdf5_file : "result.h5");
        ResultReader reader(h5.string());
        steps[i] = static_cast<double>(reader.steps());
        for (auto& c : channels) vectorStats(reader.series("/timeseries/" + c.name), d.percentile, &c.stats[i * 16]);
        if (readable[i] && scenarios[i].scene.type.kind == SimulationType::Kind::Dp) {
          const DpSpec& dp = scenarios[i].scene.type.dp;
          const double sp[3] = {dp.setpoint.x(), dp.setpoint.y(), dp.setpoint.z()};
          const double mt[3] = {dp.max_thrust.x(), dp.max_thrust.y(), dp.max_thrust.z()};
          const SweepDpStats st = sweepDpStats(reader.series("/timeseries/thrust_force_N").values,
                                               reader.series("/timeseries/thrust_torque_Nm").values,
                                               reader.series("/timeseries/position_m").values,
                                               reader.series("/timeseries/rpy_rad").values, sp, mt);
          for (int k = 0; k < 3; ++k) utilisation[i * 3 + static_cast<std::size_t>(k)] = st.thrust_utilisation[k];
          pos_err[i] = st.max_position_error_m;
          head_err[i] = st.max_heading_error_rad;
        }
      } catch (const std::exception& e) {
        status[i] = 1;
        errors[i] = std::string("result unreadable: ") + e.what();
      }
    }
    (status[i] == 0 ? counts.ok : status[i] == 1 ? counts.failed : counts.not_run) += 1;
  }

  // ---- summary.h5 ----
  const std::string h5_path = (fs::path(out_dir) / "summary.h5").string();
  const std::string tmp_path = h5_path + ".tmp";
  {
    Hdf5File f(tmp_path, Hdf5File::Mode::Create);
    f.setAttribute("/", "format", std::string("icetank-sweep-summary"));
    f.setAttribute("/", "format_version", std::int64_t{1});
    f.setAttribute("/", "sweep_file", d.file);
    f.setAttribute("/", "base", d.base);
    f.setAttribute("/", "combine", std::string(d.combine == SweepDescription::Combine::Grid ? "grid" : "zip"));
    f.setAttribute("/", "runs", static_cast<std::int64_t>(R));
    f.setAttribute("/", "percentile", d.percentile);
    f.setAttribute("/", "statistics", std::string("over all written steps; mean, std (1/n) signed; max, percentile of |value|"));
    f.writeDataset("/runs/index", index);
    f.writeDataset("/runs/status", status);
    f.setAttribute("/runs/status", "meaning", std::string("0 ok, 1 failed, 2 not run"));
    f.writeDataset("/runs/seed", seed);
    f.writeDataset("/runs/steps", steps);
    f.writeDataset("/runs/wall_time_s", wall);
    f.setAttribute("/runs/wall_time_s", "units", std::string("s"));
    f.createGroup("/runs/errors");
    for (std::size_t i = 0; i < R; ++i)
      if (!errors[i].empty()) f.setAttribute("/runs/errors", sweepRunFolderName(index[i]), errors[i]);
    for (std::size_t p = 0; p < d.parameters.size(); ++p) {
      const SweepParameter& par = d.parameters[p];
      const std::string ds = "/parameters/" + datasetName(par.name);
      bool numeric = true;
      for (const auto& v : par.values) numeric &= v.numeric;
      if (numeric) {
        std::vector<double> col(R);
        for (std::size_t i = 0; i < R; ++i) col[i] = par.values[plan.runs[i].value_index[p]].number;
        f.writeDataset(ds, col);
      } else {
        std::vector<std::int64_t> col(R);
        std::string list;
        for (std::size_t i = 0; i < R; ++i) col[i] = static_cast<std::int64_t>(plan.runs[i].value_index[p]);
        for (const auto& v : par.values) list += (list.empty() ? "" : " ") + v.text;
        f.writeDataset(ds, col);
        f.setAttribute(ds, "values", list);   // the dataset holds indices into this list
      }
      f.setAttribute(ds, "name", par.name);
      f.setAttribute(ds, "kind", std::string(par.kind == SweepParameter::Kind::Path ? "value"
                                              : par.kind == SweepParameter::Kind::Free ? "free" : "direction"));
      if (!par.path.empty()) f.setAttribute(ds, "path", par.path);
    }
    for (const auto& c : channels) {
      for (int s = 0; s < 4; ++s) {
        std::vector<double> col(R * 4);
        for (std::size_t i = 0; i < R; ++i)
          for (int k = 0; k < 4; ++k) col[i * 4 + static_cast<std::size_t>(k)] = c.stats[i * 16 + static_cast<std::size_t>(s * 4 + k)];
        const std::string ds = "/loads/" + c.name + "/" + kStatNames[s];
        f.writeDataset(ds, col, 4);
        f.setAttribute(ds, "columns", std::string("x y z magnitude"));
        f.setAttribute(ds, "units", std::string("N"));
      }
    }
    if (any_dp) {
      f.writeDataset("/dp/thrust_utilisation", utilisation, 3);
      f.setAttribute("/dp/thrust_utilisation", "columns", std::string("surge sway yaw"));
      f.writeDataset("/dp/max_position_error_m", pos_err);
      f.writeDataset("/dp/max_heading_error_rad", head_err);
    }
    f.close();
  }
  fs::rename(tmp_path, h5_path);

  // ---- summary.csv: the same rows; wall_time_s last so that a comparison can drop it ----
  std::ofstream csv(fs::path(out_dir) / "summary.csv", std::ios::trunc);
  csv << "run,status,seed,steps";
  for (const auto& p : d.parameters) csv << "," << p.name;
  for (const auto& c : channels)
    for (int s = 0; s < 4; ++s)
      for (int k = 0; k < 4; ++k) csv << "," << c.name << "_" << kComponents[k] << "_" << kStatNames[s];
  if (any_dp) csv << ",thrust_utilisation_surge,thrust_utilisation_sway,thrust_utilisation_yaw,max_position_error_m,max_heading_error_rad";
  csv << ",error,wall_time_s\n";
  for (std::size_t i = 0; i < R; ++i) {
    csv << index[i] << "," << status[i] << "," << seed[i] << "," << num(steps[i]);
    for (std::size_t p = 0; p < d.parameters.size(); ++p) csv << "," << d.parameters[p].values[plan.runs[i].value_index[p]].text;
    for (const auto& c : channels)
      for (int s = 0; s < 16; ++s) csv << "," << num(c.stats[i * 16 + static_cast<std::size_t>(s)]);
    if (any_dp)
      csv << "," << num(utilisation[i * 3]) << "," << num(utilisation[i * 3 + 1]) << "," << num(utilisation[i * 3 + 2]) << ","
          << num(pos_err[i]) << "," << num(head_err[i]);
    csv << "," << csvQuoted(errors[i]) << "," << num(wall[i]) << "\n";
  }
  return counts;
}

}  // namespace icetank
