// icetank mesh hull (placeholder until the parametric hulls land: says so and fails).
#include "apps/commands.hpp"

#include <iostream>

namespace icetank::cli {

int meshHullCommand(const Args&) {
  std::cerr << "icetank mesh hull: not available in this build yet\n";
  return 1;
}

}  // namespace icetank::cli
