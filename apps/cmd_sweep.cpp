// icetank sweep: a study of many runs of one base scenario (docs/sweep.md). Reads and checks the sweep
// description, expands the runs, checks every run's scenario before any run starts, then executes what is
// not complete yet — J child processes at a time on one machine, across ranks under mpirun, or the single
// run of a Slurm array task — and writes the summary (scenarios/sweep/).
#include "apps/cli_values.hpp"
#include "apps/commands.hpp"
#include "kernels/types/input_error.hpp"
#include "kernels/types/scenario.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/sweep/local_executor.hpp"
#include "scenarios/sweep/mpi_executor.hpp"
#include "scenarios/sweep/run_task.hpp"
#include "scenarios/sweep/sweep_description.hpp"
#include "scenarios/sweep/sweep_plan.hpp"
#include "scenarios/sweep/sweep_summary.hpp"

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <thread>

namespace icetank::cli {

namespace {

// SIGTERM (a job's wall-time limit, scancel) and SIGINT (Ctrl-C) end the sweep cleanly: cut runs write a
// checkpoint and resume when the sweep is started again. No SA_RESTART, so waitpid wakes up at once.
volatile bool g_stop = false;
volatile std::sig_atomic_t g_signal = 0;
extern "C" void onSweepStopSignal(int sig) {
  g_signal = sig;
  g_stop = true;
}
void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSweepStopSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGTERM, &sa, nullptr);
  ::sigaction(SIGINT, &sa, nullptr);
}

constexpr std::int64_t kMaxJobs = 4096;   // child processes at a time; far beyond any one machine's cores
constexpr std::int64_t kMaxTask = std::numeric_limits<std::int64_t>::max();   // run indices are int64

const char* const kUsage =
    "usage: icetank sweep SWEEP.xml --out DIR [--jobs J] [--task N] [--dry-run] [--summary-only] [--retry-failed] [--quiet]\n"
    "  --jobs J         runs at a time on this machine, 1..4096 (default: cores / threads_per_run)\n"
    "  --task N         run only run N >= 0 (also SLURM_ARRAY_TASK_ID); collect with --summary-only\n"
    "  --dry-run        check the sweep and list its runs; run nothing\n"
    "  --summary-only   write DIR/summary.h5 and summary.csv from the run folders\n"
    "  --retry-failed   run again the runs that have a FAILED marker\n"
    "under mpirun -n K: rank 0 hands out the runs to ranks 1..K-1\n";

void printRun(const SweepPlan& plan, const SweepRun& run, const std::string& rejected) {
  std::cout << "  " << sweepRunFolderName(run.index) << ":";
  const auto& params = plan.description.parameters;
  for (std::size_t p = 0; p < params.size(); ++p) std::cout << " " << params[p].name << "=" << params[p].values[run.value_index[p]].text;
  if (run.seed_overridden) std::cout << " seed=" << run.seed;
  if (!rejected.empty()) std::cout << "  [" << rejected << "]";
  std::cout << "\n";
}

}  // namespace

int sweepCommand(const Args& args) {
  std::string sweep_file, out_dir;
  std::int64_t task = -1;
  int jobs = 0;
  bool dry_run = false, summary_only = false, retry_failed = false, quiet = false, child = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out") out_dir = outputDirectoryOption(a, optionValue(args, i));
    else if (a == "--jobs") jobs = static_cast<int>(integerOption(a, optionValue(args, i), 1, kMaxJobs));
    else if (a == "--task") task = integerOption(a, optionValue(args, i), 0, kMaxTask);
    else if (a == "--dry-run") dry_run = true;
    else if (a == "--summary-only") summary_only = true;
    else if (a == "--retry-failed") retry_failed = true;
    else if (a == "--quiet") quiet = true;
    else if (a == "--child") child = true;   // started by the local executor: the parent has checked the plan
    else if (!a.empty() && a[0] == '-') throw UnknownOption(a);
    else if (sweep_file.empty()) sweep_file = a;
    else {
      std::cerr << "icetank sweep: more than one sweep file given\n" << kUsage;
      return 2;
    }
  }
  if (sweep_file.empty() || out_dir.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  if (task < 0 && !summary_only && !dry_run)
    if (const char* slurm = std::getenv("SLURM_ARRAY_TASK_ID")) task = integerOption("SLURM_ARRAY_TASK_ID", slurm, 0, kMaxTask);

  SweepPlan plan;
  std::vector<std::string> rejected;
  try {
    plan = expandSweep(readSweepFile(sweep_file));
    if (!child) rejected = validateSweepPlan(plan);
  } catch (const InputError& e) {
    std::cerr << "icetank sweep: " << e.what() << "\nno run was started\n";
    return 1;
  }
  const auto R = static_cast<std::int64_t>(plan.runs.size());
  const int tpr = plan.description.threads_per_run;
  Runtime runtime(tpr);
  installStopHandlers();

  if (dry_run) {
    std::cout << "sweep " << sweep_file << ": " << R << " run(s) of " << plan.description.base << "\n";
    for (const auto& run : plan.runs) printRun(plan, run, rejected[static_cast<std::size_t>(run.index)]);
    return 0;
  }
  std::filesystem::create_directories(out_dir);

  if (task >= 0) {   // one run: a child of the local executor, or a Slurm array task
    if (task >= R) {
      std::cerr << "icetank sweep: run " << task << " does not exist; the sweep has " << R << " runs (0.." << R - 1 << ")\n";
      return 2;
    }
    const SweepRunState state = sweepRunState(out_dir, task);
    if (state == SweepRunState::Done || (state == SweepRunState::Failed && !retry_failed && !child)) {
      if (!quiet) std::cout << "sweep: run " << task << " is complete already; nothing to do\n";
      return 0;
    }
    const SweepRunOutcome o = executeSweepRun(plan, task, out_dir, quiet, &g_stop);
    if (o.interrupted) {
      if (!quiet) std::cout << "sweep: run " << task << " " << o.error << "; run the same command to resume it\n";
      return 128 + static_cast<int>(g_signal);
    }
    return o.ok ? 0 : 1;
  }

  const bool under_mpi = startedByMpiLauncher();
  const bool root = !under_mpi || mpiLauncherRank() == 0;
  if (!summary_only) {
    std::vector<std::int64_t> pending;
    std::int64_t skipped = 0;
    for (const auto& run : plan.runs) {
      const SweepRunState state = sweepRunState(out_dir, run.index);
      if (state == SweepRunState::Done || (state == SweepRunState::Failed && !retry_failed)) {
        ++skipped;
        continue;
      }
      const std::string& why = rejected[static_cast<std::size_t>(run.index)];
      if (!why.empty()) {
        if (root) {
          markSweepRunFailed(out_dir, run.index, why, 0.0);
          if (!quiet) std::cerr << "sweep: run " << run.index << " " << why << "\n";
        }
        continue;
      }
      pending.push_back(run.index);
    }
    if (root && !quiet)
      std::cout << "sweep: " << R << " run(s): " << pending.size() << " to run, " << skipped << " complete already\n"
                << std::flush;
    if (under_mpi) {
      if (!sweepMpiAvailable()) {
        std::cerr << "icetank sweep: started by mpirun, but this icetank was built without MPI\n";
        return 1;
      }
      const auto outcomes = runSweepWithMpi(plan, pending, out_dir, quiet, &g_stop);
      if (!outcomes) return 0;   // ranks other than 0 are done
    } else {
      const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      int j = jobs > 0 ? jobs : defaultSweepJobs(tpr);
      if (j * tpr > cores) {
        const int fit = std::max(1, cores / tpr);
        std::cerr << "sweep: --jobs " << j << " x threads_per_run " << tpr << " exceeds " << cores << " cores; using " << fit
                  << " job(s)\n";
        j = fit;
      }
      LocalSweepOptions lo;
      lo.sweep_file = sweep_file;
      lo.out_dir = out_dir;
      lo.jobs = j;
      lo.quiet = quiet;
      lo.stop = &g_stop;
      runSweepLocally(pending, lo);
    }
  }
  if (!root) return 0;   // --summary-only under mpirun: rank 0 writes it
  const SweepSummaryCounts c = writeSweepSummary(plan, out_dir);
  std::cout << "sweep: " << c.ok << " ok, " << c.failed << " failed, " << c.not_run << " not run; summary in "
            << (std::filesystem::path(out_dir) / "summary.h5").string() << " and summary.csv\n";
  if (g_stop) {
    std::cout << "sweep: stopped by signal " << g_signal << "; the runs it cut have checkpoints and resume when the "
              << "same command is run again\n";
    return 128 + static_cast<int>(g_signal);
  }
  return c.failed > 0 || c.not_run > 0 ? 1 : 0;
}

}  // namespace icetank::cli
