#pragma once
// Runs of a sweep across the ranks of `mpirun -n K icetank sweep ...`: rank 0 keeps the work queue and hands
// out one run index at a time (dynamic load balancing: a rank that finishes early asks for the next run);
// ranks 1..K-1 run what they are given in their own process (run_task). With K = 1, rank 0 runs them all.
// MPI is initialised only here, and only when the process was started by an MPI launcher, so a plain
// `icetank sweep` never touches MPI. Built only when CMake finds MPI (ICETANK_HAVE_MPI).
#include "scenarios/sweep/run_task.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace icetank {

// True when an MPI launcher started this process (OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK is set).
bool startedByMpiLauncher();
// This process's rank as the launcher tells it (OMPI_COMM_WORLD_RANK, PMI_RANK, PMIX_RANK), 0 without one;
// lets rank 0 alone touch run folders before MPI is initialised.
int mpiLauncherRank();
// True when this build has the MPI executor.
bool sweepMpiAvailable();

// Initialises MPI, runs `indices` across the ranks, finalises MPI. Rank 0 gets the outcomes (ascending
// index); the other ranks get nullopt. Throws std::runtime_error when MPI is not built in. `stop` (a
// signal handler's flag; mpirun forwards SIGTERM and SIGINT to the ranks) ends the runs with checkpoints.
std::optional<std::vector<SweepRunOutcome>> runSweepWithMpi(const SweepPlan& plan, const std::vector<std::int64_t>& indices,
                                                            const std::string& out_dir, bool quiet,
                                                            const volatile bool* stop = nullptr);

}  // namespace icetank
