// libFuzzer target: the OBJ reader (io/obj_mesh.hpp) as fluid mesh, as collision pieces and as a report.
#include "kernels/types/input_error.hpp"
#include "io/obj_mesh.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = icetank::fuzz::writeScratch(data, size, ".obj");
  try {
    (void)icetank::loadFluidMesh(path, 1.0);
  } catch (const icetank::InputError&) {
  }
  try {
    (void)icetank::loadCollisionPieces(path, 0.5);
  } catch (const icetank::InputError&) {
  }
  return 0;
}
