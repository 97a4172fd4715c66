// Test main: initialises the parallel runtime (Kokkos + TBB) before any test touches a View.
// `--threads N` (or ICETANK_THREADS) sets the worker count; CTest runs every suite at 1 and 2 threads.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "kernels/runtime.hpp"

#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char* argv[]) {
  int threads = 0;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::string(argv[i]) == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
      continue;
    }
    rest.push_back(argv[i]);
  }
  icetank::Runtime runtime(threads);
  return Catch::Session().run(static_cast<int>(rest.size()), rest.data());
}
