// icetank field (placeholder until its issue lands: says so and fails, never pretends to work).
#include "apps/commands.hpp"

#include <iostream>

namespace icetank::cli {

int fieldCommand(const Args&) {
  std::cerr << "icetank field: not available in this build yet\n";
  return 1;
}

}  // namespace icetank::cli
