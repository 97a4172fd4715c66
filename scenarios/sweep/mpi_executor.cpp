// MPI work queue for sweeps (mpi_executor.hpp). Messages (MPI_INT64_T):
//   worker -> 0, tag kTagResult: {finished run index or -1 for "ready", status 0 ok / 1 failed}
//   0 -> worker, tag kTagWork:   {run index to do, or -1: no more work, stop}
// The outcome itself (error text, wall time) travels through the run folder's marker files, which rank 0
// reads after the last run, so the summary does not depend on which rank ran what.
#include "scenarios/sweep/mpi_executor.hpp"

#include <chrono>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <stdexcept>
#include <thread>

#ifdef ICETANK_HAVE_MPI
#include <mpi.h>
#endif

namespace icetank {

bool startedByMpiLauncher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMI_RANK", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

int mpiLauncherRank() {
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* r = std::getenv(v)) return std::atoi(r);
  return 0;
}

#ifndef ICETANK_HAVE_MPI

bool sweepMpiAvailable() { return false; }

std::optional<std::vector<SweepRunOutcome>> runSweepWithMpi(const SweepPlan&, const std::vector<std::int64_t>&,
                                                            const std::string&, bool, const volatile bool*) {
  throw std::runtime_error("this icetank was built without MPI; run the sweep without mpirun (--jobs J)");
}

#else

namespace {
constexpr int kTagResult = 1, kTagWork = 2;

// Waits for a message without spinning a core at 100 % (OpenMPI's blocking receive busy-polls; rank 0 shares
// the machine with the ranks that compute).
void politeWait(MPI_Request* request, MPI_Status* status) {
  int flag = 0;
  for (;;) {
    MPI_Test(request, &flag, status);
    if (flag) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void coordinate(const std::vector<std::int64_t>& indices, int size, bool quiet) {
  std::deque<std::int64_t> queue(indices.begin(), indices.end());
  int active = size - 1;
  while (active > 0) {
    std::int64_t msg[2] = {0, 0};
    MPI_Request req;
    MPI_Status st;
    MPI_Irecv(msg, 2, MPI_INT64_T, MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &req);
    politeWait(&req, &st);
    if (!quiet && msg[0] >= 0)
      std::cout << "sweep: run " << msg[0] << (msg[1] == 0 ? " done" : " FAILED") << " on rank " << st.MPI_SOURCE << "\n"
                << std::flush;
    std::int64_t work = -1;
    if (!queue.empty()) {
      work = queue.front();
      queue.pop_front();
      if (!quiet) std::cout << "sweep: run " << work << " -> rank " << st.MPI_SOURCE << "\n" << std::flush;
    } else {
      --active;
    }
    MPI_Send(&work, 1, MPI_INT64_T, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
  }
}

void work(const SweepPlan& plan, const std::string& out_dir, const volatile bool* stop) {
  std::int64_t msg[2] = {-1, 0};
  for (;;) {
    MPI_Send(msg, 2, MPI_INT64_T, 0, kTagResult, MPI_COMM_WORLD);
    std::int64_t index = -1;
    MPI_Request req;
    MPI_Status st;
    MPI_Irecv(&index, 1, MPI_INT64_T, 0, kTagWork, MPI_COMM_WORLD, &req);
    politeWait(&req, &st);
    if (index < 0) return;
    const SweepRunOutcome o = executeSweepRun(plan, index, out_dir, true, stop);
    msg[0] = index;
    msg[1] = o.ok ? 0 : 1;
  }
}
}  // namespace

bool sweepMpiAvailable() { return true; }

std::optional<std::vector<SweepRunOutcome>> runSweepWithMpi(const SweepPlan& plan, const std::vector<std::int64_t>& indices,
                                                            const std::string& out_dir, bool quiet,
                                                            const volatile bool* stop) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank == 0 && !quiet)
    std::cout << "sweep: " << indices.size() << " run(s) on " << (size > 1 ? size - 1 : 1) << " MPI rank(s)\n" << std::flush;
  if (size == 1) {
    for (std::int64_t i : indices) executeSweepRun(plan, i, out_dir, quiet, stop);
  } else if (rank == 0) {
    coordinate(indices, size, quiet);
  } else {
    work(plan, out_dir, stop);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  if (rank != 0) return std::nullopt;
  std::vector<SweepRunOutcome> out;
  for (std::int64_t i : indices) out.push_back(readSweepRunOutcome(out_dir, i));
  return out;
}

#endif

}  // namespace icetank
