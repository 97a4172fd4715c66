// libFuzzer target: the HDF5 result reader used by `icetank render` and `view` (io/result_reader.hpp), every
// accessor on whatever file HDF5 agrees to open. The input is opened from memory (HDF5's core driver): no
// scratch file is written and re-read per input.
#include "io/hdf5_file.hpp"
#include "kernels/types/input_error.hpp"
#include "io/result_reader.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const icetank::ResultReader reader("fuzz_input.h5", data, size);
    for (const char* group : {"/timeseries", "/counters", "/timings"})
      for (const auto& name : reader.seriesNames(group)) (void)reader.series(std::string(group) + "/" + name);
    (void)reader.steps();
    (void)reader.attribute("scenario_xml");
    (void)reader.numberAttribute("time_step_s");
    for (std::size_t k = 0; k < reader.snapshots().size() && k < 4; ++k) (void)reader.readSnapshot(k);
    if (!reader.snapshots().empty()) (void)reader.nearestSnapshot(0.5);
    (void)reader.vesselGeometry();
    (void)reader.tank();
    (void)reader.fractureEvents();
  } catch (const icetank::Hdf5Error&) {
  } catch (const icetank::InputError&) {
  }
  return 0;
}
