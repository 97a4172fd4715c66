// icetank sweep (placeholder until its issue lands: says so and fails, never pretends to work).
#include "apps/commands.hpp"

#include <iostream>

namespace icetank::cli {

int sweepCommand(const Args&) {
  std::cerr << "icetank sweep: not available in this build yet\n";
  return 1;
}

}  // namespace icetank::cli
