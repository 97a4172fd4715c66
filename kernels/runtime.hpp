#pragma once
// Process-wide parallel runtime: Kokkos initialisation and the thread count of the TBB pool.
// Create one Runtime in main() (or the test main) before touching any Kokkos View.
#include <memory>
#include <string>

namespace icetank {

class Runtime {
 public:
  // threads <= 0: the ICETANK_THREADS environment variable if set, else all hardware threads.
  explicit Runtime(int threads = 0);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // Changes the number of worker threads (the scenario may ask for a count after start-up).
  void setThreads(int threads);
  int threads() const { return threads_; }

  // "Kokkos Serial + TBB (2 threads)" and the like, for `icetank info` and output attributes.
  static std::string executionSpaceDescription();
  static Runtime* instance();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int threads_ = 1;
};

}  // namespace icetank
