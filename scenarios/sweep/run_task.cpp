// One sweep run in this process (run_task.hpp).
#include "scenarios/sweep/run_task.hpp"

#include "kernels/types/input_error.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/step/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace icetank {

namespace fs = std::filesystem;

namespace {

// Writes `text` to `path` through a temporary file and a rename, so a marker is never half written.
void writeFileAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

std::string readWholeFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string wallText(double wall_time_s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f\n", wall_time_s);
  return buf;
}

// The run continued from its checkpoint, or null when it has none that fits (then it starts from scratch and
// the unusable checkpoint is overwritten by the first new one).
std::unique_ptr<Simulation> resumeFromCheckpoint(const Scenario& scenario, SimulationOptions options,
                                                 const fs::path& dir, std::int64_t index, bool quiet) {
  const fs::path checkpoint = dir / (scenario.output.checkpoint_file.empty() ? "-" : scenario.output.checkpoint_file);
  if (scenario.output.checkpoint_file.empty() || !fs::exists(checkpoint)) return nullptr;
  try {
    options.restart = std::make_shared<const Checkpoint>(readCheckpointFile(checkpoint.string()));
    options.restart_path = checkpoint.string();
    auto sim = std::make_unique<Simulation>(scenario, options);
    // Said even when quiet: a child's console is its log.txt, and the log should say where the run went on.
    std::cout << "sweep: run " << index << ": resumed from " << checkpoint.string() << " at step " << sim->stepsDone()
              << "\n" << std::flush;
    return sim;
  } catch (const InputError& e) {
    if (!quiet) std::cout << "sweep: run " << index << ": starting from scratch: " << e.what() << "\n" << std::flush;
    return nullptr;
  }
}

}  // namespace

std::string sweepRunDirectory(const std::string& out_dir, std::int64_t index) {
  return (fs::path(out_dir) / sweepRunFolderName(index)).string();
}

SweepRunState sweepRunState(const std::string& out_dir, std::int64_t index) {
  const fs::path dir = sweepRunDirectory(out_dir, index);
  if (fs::exists(dir / "DONE")) return SweepRunState::Done;
  if (fs::exists(dir / "FAILED")) return SweepRunState::Failed;
  return SweepRunState::Pending;
}

SweepRunOutcome readSweepRunOutcome(const std::string& out_dir, std::int64_t index) {
  SweepRunOutcome o;
  o.index = index;
  o.wall_time_s = std::nan("");
  const fs::path dir = sweepRunDirectory(out_dir, index);
  const SweepRunState state = sweepRunState(out_dir, index);
  if (state == SweepRunState::Pending) {
    o.error = "not run";
    return o;
  }
  o.ok = state == SweepRunState::Done;
  if (!o.ok) {
    o.error = readWholeFile(dir / "FAILED");
    while (!o.error.empty() && (o.error.back() == '\n' || o.error.back() == '\r')) o.error.pop_back();
  }
  if (fs::exists(dir / "wall_time_s")) {
    std::istringstream in(readWholeFile(dir / "wall_time_s"));
    double w = 0;
    if (in >> w) o.wall_time_s = w;
  }
  return o;
}

void clearSweepRunMarkers(const std::string& out_dir, std::int64_t index) {
  const fs::path dir = sweepRunDirectory(out_dir, index);
  std::error_code ec;
  for (const char* m : {"DONE", "FAILED", "wall_time_s"}) fs::remove(dir / m, ec);
}

void markSweepRunFailed(const std::string& out_dir, std::int64_t index, const std::string& message,
                        double wall_time_s) {
  const fs::path dir = sweepRunDirectory(out_dir, index);
  fs::create_directories(dir);
  writeFileAtomically(dir / "wall_time_s", wallText(wall_time_s));
  writeFileAtomically(dir / "FAILED", message + "\n");
}

SweepRunOutcome executeSweepRun(const SweepPlan& plan, std::int64_t index, const std::string& out_dir, bool quiet,
                                const volatile bool* stop) {
  SweepRunOutcome outcome;
  outcome.index = index;
  const fs::path dir = sweepRunDirectory(out_dir, index);
  const auto t0 = std::chrono::steady_clock::now();
  if (stop && *stop) {   // stopping: a run handed out now stays pending, untouched
    outcome.interrupted = true;
    outcome.error = "not started: the sweep is stopping";
    return outcome;
  }
  try {
    if (index < 0 || index >= static_cast<std::int64_t>(plan.runs.size()))
      throw std::out_of_range("run " + std::to_string(index) + " does not exist");
    fs::create_directories(dir);
    clearSweepRunMarkers(out_dir, index);
    Scenario scenario;
    try {
      scenario = loadSweepRunScenario(plan.description, plan.runs[static_cast<std::size_t>(index)]);
    } catch (const InputError& e) {   // the same text as validateSweepPlan gives, whoever runs it
      throw std::runtime_error(std::string("rejected before start: ") + e.what());
    }
    if (scenario.output.hdf5_file.empty()) scenario.output.hdf5_file = "result.h5";   // the summary reads it
    if (Runtime* rt = Runtime::instance()) rt->setThreads(plan.description.threads_per_run);
    SimulationOptions options;
    options.output_directory = dir.string();
    options.write_output = true;
    options.steps = plan.description.steps;
    std::unique_ptr<Simulation> sim = resumeFromCheckpoint(scenario, options, dir, index, quiet);
    if (!sim) sim = std::make_unique<Simulation>(scenario, options);
    if (!quiet)
      std::cout << "sweep: run " << index << ": " << sim->stepsTotal() << " steps into " << dir.string()
                << (sim->stepsDone() > 0 ? " from step " + std::to_string(sim->stepsDone()) : std::string()) << "\n"
                << std::flush;
    sim->run({}, stop);
    if (sim->stepsDone() < sim->stepsTotal()) {   // stopped by a signal: save the state, leave no marker
      std::string why;
      if (!sim->writeCheckpoint(&why)) throw std::runtime_error("stopped at step " + std::to_string(sim->stepsDone()) +
                                                                " without a checkpoint: " + why);
      outcome.interrupted = true;
      outcome.error = "interrupted at step " + std::to_string(sim->stepsDone()) + "; checkpoint written";
      sim.reset();
      return outcome;
    }
    sim->finish();
    sim.reset();   // the result is closed here, before DONE
    outcome.ok = true;
  } catch (const std::exception& e) {
    outcome.ok = false;
    outcome.error = e.what();
  } catch (...) {
    outcome.ok = false;
    outcome.error = "unknown exception";
  }
  outcome.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (outcome.ok) {
    writeFileAtomically(dir / "wall_time_s", wallText(outcome.wall_time_s));
    writeFileAtomically(dir / "DONE", "ok\n");
  } else {
    markSweepRunFailed(out_dir, index, outcome.error, outcome.wall_time_s);
  }
  if (!quiet && !outcome.ok && !outcome.interrupted) std::cerr << "sweep: run " << index << " failed: " << outcome.error << "\n";
  return outcome;
}

}  // namespace icetank
