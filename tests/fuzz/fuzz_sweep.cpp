// libFuzzer target: the sweep description reader (scenarios/sweep/sweep_description.hpp).
#include "kernels/types/input_error.hpp"
#include "scenarios/sweep/sweep_description.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    // Base paths resolve against a folder that does not exist: only built-in base names are accepted.
    (void)icetank::readSweepText(icetank::fuzz::text(data, size), "fuzz.xml", "/nonexistent");
  } catch (const icetank::InputError&) {
  }
  return 0;
}
