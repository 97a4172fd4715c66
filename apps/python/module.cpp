// The Python module `icetank`: run, step and steer icetank from Python with numpy arrays (docs/python.md).
// The parallel runtime is initialised once at import (ICETANK_THREADS or all cores; icetank.set_threads
// changes it) and finalised at interpreter exit once no Simulation is alive.
#include "apps/python/py_bindings.hpp"

#include "icetank_build_info.hpp"
#include "kernels/runtime.hpp"

#include <memory>

namespace py = pybind11;

namespace icetank::python {

namespace {
std::unique_ptr<Runtime> g_runtime;
}  // namespace

void ensureRuntime() {
  if (!g_runtime && !Runtime::instance()) g_runtime = std::make_unique<Runtime>(0);
}

}  // namespace icetank::python

PYBIND11_MODULE(icetank, m) {
  using namespace icetank;
  m.doc() = "icetank: a numerical ice tank (ships and structures in broken and level ice). See docs/python.md.";
  m.attr("__version__") = ICETANK_VERSION;
  python::ensureRuntime();
  m.def("set_threads", [](int threads) {
          if (threads < 0 || threads > 4096) throw py::value_error("threads must be 0..4096 (0: all cores)");
          python::ensureRuntime();
          Runtime::instance()->setThreads(threads);
        },
        py::arg("threads"), "Worker threads for every following step (0: all hardware threads).");
  m.def("threads", [] { return Runtime::instance() ? Runtime::instance()->threads() : 0; },
        "The current number of worker threads.");
  m.def("execution_space", [] { return Runtime::executionSpaceDescription(); });
  python::registerExceptions(m);
  python::registerScenario(m);
  python::registerSimulation(m);
}
