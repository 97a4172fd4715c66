#pragma once
// One run of a sweep, executed in this process: the run's scenario (base + overrides) is run into
// OUT/run_NNNN/ exactly like `icetank run` would, and its state is recorded in marker files there:
//   wall_time_s  the run's wall-clock time [s] (text), written first
//   DONE         written after the result is closed: the run is complete and is never run again
//   FAILED       the error message (InputError, SimulationDiverged, any exception): the run is not retried
//                unless the sweep is restarted with --retry-failed
// A run folder with neither marker (a killed process, a Slurm time-out) is run again: from its checkpoint
// (OUT/run_NNNN/checkpoint.ckpt, written periodically and when the run is stopped by SIGTERM/SIGINT) when
// it has one that fits the run, else from scratch.
#include "scenarios/sweep/sweep_plan.hpp"

#include <cstdint>
#include <string>

namespace icetank {

enum class SweepRunState { Pending, Done, Failed };

struct SweepRunOutcome {
  std::int64_t index = 0;
  bool ok = false;
  std::string error;        // FAILED's text when !ok
  double wall_time_s = 0;   // of the run itself (NaN when unknown)
  bool interrupted = false; // stopped by `stop` with a checkpoint written: no marker, it resumes next time
};

// OUT/run_NNNN.
std::string sweepRunDirectory(const std::string& out_dir, std::int64_t index);
// Which markers run `index` has.
SweepRunState sweepRunState(const std::string& out_dir, std::int64_t index);
// The recorded outcome of a finished run (Pending gives ok = false and error "not run").
SweepRunOutcome readSweepRunOutcome(const std::string& out_dir, std::int64_t index);

// Runs run `index` here with the description's threads_per_run (a Runtime must exist) and writes its markers.
// Never throws for a failure of the run itself; `quiet` drops the per-run console lines. When `*stop` becomes
// true (a signal handler) the run ends after its current step with a checkpoint and without a marker.
SweepRunOutcome executeSweepRun(const SweepPlan& plan, std::int64_t index, const std::string& out_dir, bool quiet,
                                const volatile bool* stop = nullptr);

// Records a failure without running (a run rejected before start, a child process that died): writes
// wall_time_s and FAILED with `message`.
void markSweepRunFailed(const std::string& out_dir, std::int64_t index, const std::string& message, double wall_time_s);

// Removes DONE/FAILED/wall_time_s of run `index` (before it is run again).
void clearSweepRunMarkers(const std::string& out_dir, std::int64_t index);

}  // namespace icetank
