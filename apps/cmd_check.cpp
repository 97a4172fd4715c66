// icetank check (placeholder until its issue lands: says so and fails, never pretends to work).
#include "apps/commands.hpp"

#include <iostream>

namespace icetank::cli {

int checkCommand(const Args&) {
  std::cerr << "icetank check: not available in this build yet\n";
  return 1;
}

}  // namespace icetank::cli
