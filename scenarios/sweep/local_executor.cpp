// Concurrent sweep runs on one machine as child processes (local_executor.hpp).
#include "scenarios/sweep/local_executor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace icetank {

namespace fs = std::filesystem;

namespace {

std::string selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the icetank executable (/proc/self/exe): " + ec.message());
  return p.string();
}

// Starts one child for run `index`; its stdout and stderr go to the run folder's log.txt.
pid_t spawnRun(const std::string& exe, const LocalSweepOptions& o, std::int64_t index) {
  const fs::path dir = sweepRunDirectory(o.out_dir, index);
  fs::create_directories(dir);
  const std::string log = (dir / "log.txt").string();
  std::vector<std::string> args = {exe, "sweep", o.sweep_file, "--out", o.out_dir, "--task", std::to_string(index),
                                   "--quiet", "--child"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + exe + ": " + std::strerror(rc));
  return pid;
}

std::string describeExit(int status) {
  if (WIFSIGNALED(status)) return "the run's process was killed by signal " + std::to_string(WTERMSIG(status));
  return "the run's process ended with exit code " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

int defaultSweepJobs(int threads_per_run) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, threads_per_run));
}

std::vector<SweepRunOutcome> runSweepLocally(const std::vector<std::int64_t>& indices, const LocalSweepOptions& o) {
  const std::string exe = o.executable.empty() ? selfExecutable() : o.executable;
  const int jobs = std::max(1, o.jobs);
  std::map<pid_t, std::int64_t> running;
  std::map<std::int64_t, SweepRunOutcome> done;
  std::size_t next = 0;
  bool forwarded = false;
  auto stopping = [&] { return o.stop && *o.stop; };
  while ((next < indices.size() && !stopping()) || !running.empty()) {
    if (stopping() && !forwarded) {
      // The children may not have had the signal themselves (a `kill` of this process alone).
      for (const auto& r : running) ::kill(r.first, SIGTERM);
      forwarded = true;
    }
    while (!stopping() && next < indices.size() && static_cast<int>(running.size()) < jobs) {
      const std::int64_t index = indices[next++];
      clearSweepRunMarkers(o.out_dir, index);
      running[spawnRun(exe, o, index)] = index;
      if (!o.quiet) std::cout << "sweep: started run " << index << "\n" << std::flush;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;   // not one of ours
    const std::int64_t index = it->second;
    running.erase(it);
    const bool stopped_by_signal = WIFEXITED(status) && WEXITSTATUS(status) > 128;
    if (stopped_by_signal && sweepRunState(o.out_dir, index) == SweepRunState::Pending) {
      if (!o.quiet) std::cout << "sweep: run " << index << " stopped with a checkpoint; it resumes next time\n" << std::flush;
      done[index] = readSweepRunOutcome(o.out_dir, index);
      continue;
    }
    if (sweepRunState(o.out_dir, index) == SweepRunState::Pending)
      markSweepRunFailed(o.out_dir, index, describeExit(status) + " without a result (see " +
                                               sweepRunFolderName(index) + "/log.txt)",
                         std::nan(""));
    done[index] = readSweepRunOutcome(o.out_dir, index);
    if (!o.quiet)
      std::cout << "sweep: run " << index << (done[index].ok ? " done" : " FAILED: " + done[index].error) << "\n"
                << std::flush;
  }
  std::vector<SweepRunOutcome> out;
  for (std::int64_t i : indices) out.push_back(done[i]);
  return out;
}

}  // namespace icetank
