#include "kernels/runtime.hpp"

#include "kernels/parallel.hpp"

#include <tbb/global_control.h>

#include <cstdlib>
#include <string>
#include <thread>

namespace icetank {

namespace {
Runtime* g_runtime = nullptr;

int resolveThreads(int requested) {
  if (requested > 0) return requested;
  if (const char* env = std::getenv("ICETANK_THREADS")) {
    const int n = std::atoi(env);
    if (n > 0) return n;
  }
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? static_cast<int>(hw) : 1;
}
}  // namespace

struct Runtime::Impl {
  std::unique_ptr<Kokkos::ScopeGuard> kokkos;
  std::unique_ptr<tbb::global_control> tbb_limit;
};

Runtime::Runtime(int threads) : impl_(std::make_unique<Impl>()) {
  threads_ = resolveThreads(threads);
  if (!Kokkos::is_initialized()) {
    Kokkos::InitArguments args;
    args.num_threads = threads_;
    args.disable_warnings = true;
    impl_->kokkos = std::make_unique<Kokkos::ScopeGuard>(args);
  }
  setThreads(threads_);
  g_runtime = this;
}

Runtime::~Runtime() {
  if (g_runtime == this) g_runtime = nullptr;
}

void Runtime::setThreads(int threads) {
  threads_ = resolveThreads(threads);
  impl_->tbb_limit.reset();
  impl_->tbb_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                           static_cast<std::size_t>(threads_));
}

std::string Runtime::executionSpaceDescription() {
  std::string space = Kokkos::DefaultExecutionSpace::name();
  if (detail::kKokkosIsParallel) return "Kokkos " + space;
  return "Kokkos " + space + " (kernels on TBB)";
}

Runtime* Runtime::instance() { return g_runtime; }

}  // namespace icetank
