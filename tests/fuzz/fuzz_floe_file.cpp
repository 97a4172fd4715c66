// libFuzzer target: the floe-list reader (io/floe_file.hpp) and, for what it accepts, the listed-floe checks
// (tank, overlap; scenarios/icefield/floe_list_validation.hpp) and the write/read round trip.
#include "io/floe_file.hpp"
#include "kernels/types/input_error.hpp"
#include "scenarios/icefield/floe_list_validation.hpp"
#include "tests/fuzz/fuzz_input.hpp"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = icetank::fuzz::text(data, size);
  icetank::FloeFileDefaults defaults;
  defaults.breakable_length_ratio = 5;
  try {
    std::vector<std::uint32_t> lines;
    const auto floes = icetank::readFloeText(text, "fuzz.floes", defaults, &lines);
    if (lines.size() != floes.size()) std::abort();
    icetank::icefield::validateListedFloes(floes, {"fuzz.floes", lines}, icetank::TankSpec{}, 1025);
    // What was accepted writes and reads back to the same outlines.
    const auto again = icetank::readFloeText(icetank::floeFileText(floes), "again.floes", defaults);
    if (again.size() != floes.size()) std::abort();
    for (std::size_t k = 0; k < floes.size(); ++k)
      if (again[k].outline_world_m != floes[k].outline_world_m) std::abort();
  } catch (const icetank::InputError&) {
  }
  return 0;
}
