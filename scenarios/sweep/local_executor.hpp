#pragma once
// Runs of a sweep on one machine, J at a time: each run is its own process, the icetank binary itself started
// as `icetank sweep SWEEP.xml --out DIR --task N --quiet` (posix_spawn), with its console output in
// DIR/run_NNNN/log.txt. A separate process per run keeps a crash, an abort or a leak of one run away from the
// others; a child that ends without writing DONE or FAILED is recorded as FAILED with its exit status.
#include "scenarios/sweep/run_task.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace icetank {

struct LocalSweepOptions {
  std::string executable;    // the icetank binary ("" : /proc/self/exe)
  std::string sweep_file;    // passed to the children as given
  std::string out_dir;
  int jobs = 1;              // runs at a time (>= 1)
  bool quiet = false;        // no per-run start/end lines
  // Set by a signal handler (SIGTERM of a job's time limit, Ctrl-C): no new run is started, the running
  // ones get SIGTERM and end with a checkpoint, and stay pending so that the next sweep resumes them.
  const volatile bool* stop = nullptr;
};

// Runs `indices` (ascending) and returns their outcomes in the same order.
std::vector<SweepRunOutcome> runSweepLocally(const std::vector<std::int64_t>& indices, const LocalSweepOptions& options);

// How many runs may share this machine: floor(cores / threads_per_run), at least 1.
int defaultSweepJobs(int threads_per_run);

}  // namespace icetank
