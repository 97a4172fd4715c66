// icetank info: what was built and how it will run.
#include "apps/cli_values.hpp"
#include "apps/commands.hpp"
#include "icetank_build_info.hpp"
#include "kernels/types/scenario.hpp"
#include "kernels/runtime.hpp"

#include <iostream>

namespace icetank::cli {

int infoCommand(const Args& args) {
  int threads = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a != "--threads") throw UnknownOption(a);
    threads = static_cast<int>(integerOption(a, optionValue(args, i), 0, kMaxThreads));
  }
  Runtime runtime(threads);
  std::cout << "icetank " << ICETANK_VERSION << "\n"
            << "build type:      " << ICETANK_BUILD_TYPE << "\n"
            << "compiler:        " << ICETANK_COMPILER << "\n"
#ifdef ICETANK_DETERMINISTIC
            << "deterministic:   yes (-ffp-contract=off, ordered reductions)\n"
#else
            << "deterministic:   no\n"
#endif
            << "execution space: " << Runtime::executionSpaceDescription() << "\n"
            << "threads:         " << runtime.threads() << "\n";
  return 0;
}

}  // namespace icetank::cli
