// libFuzzer target: the scenario XML reader (io/scenario_reader.hpp), with and without an override.
#include "kernels/types/input_error.hpp"
#include "io/scenario_reader.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml = icetank::fuzz::text(data, size);
  try {
    (void)icetank::readScenarioText(xml, "fuzz.xml", "/nonexistent");
  } catch (const icetank::InputError&) {
  }
  try {
    (void)icetank::readScenarioText(xml, "fuzz.xml", "/nonexistent", {{"scene/ice/thickness_m", "0.5"}});
  } catch (const icetank::InputError&) {
  }
  return 0;
}
