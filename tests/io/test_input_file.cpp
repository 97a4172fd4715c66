// Bounded input reading (io/input_file.hpp): devices, FIFOs, directories and oversized files are refused by
// name instead of being read until memory runs out (issue 15, item 5).
#include <catch2/catch.hpp>

#include "io/floe_file.hpp"
#include "kernels/types/input_error.hpp"
#include "io/input_file.hpp"
#include "io/obj_mesh.hpp"
#include "io/scenario_reader.hpp"

#include <fstream>
#include <functional>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

using namespace icetank;
using Catch::Matchers::Contains;

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::bad_alloc&) {
    return "bare std::bad_alloc";
  }
  return "";
}
}  // namespace

TEST_CASE("a mesh or floe path naming /dev/zero or /dev/urandom is refused as not a regular file", "[io][input_file]") {
  for (const char* dev : {"/dev/zero", "/dev/urandom"}) {
    INFO(dev);
    CHECK_THAT(errorOf([&] { loadFluidMesh(dev, 1.0); }), Contains(dev) && Contains("not a regular file"));
    CHECK_THAT(errorOf([&] { loadCollisionPieces(dev, 1.0); }), Contains(dev) && Contains("not a regular file"));
    CHECK_THAT(errorOf([&] { readFloeFile(dev, FloeFileDefaults{}); }), Contains(dev) && Contains("not a regular file"));
    CHECK_THAT(errorOf([&] { readScenarioFile(dev); }), Contains(dev) && Contains("not a regular file"));
  }
}

TEST_CASE("a FIFO and a directory are refused without blocking or reading", "[io][input_file]") {
  const std::string fifo = std::to_string(::getpid()) + "_input.fifo";
  ::unlink(fifo.c_str());
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THAT(errorOf([&] { readFloeFile(fifo, FloeFileDefaults{}); }), Contains(fifo) && Contains("not a regular file"));
  ::unlink(fifo.c_str());
  CHECK_THAT(errorOf([&] { loadFluidMesh(".", 1.0); }), Contains("is a directory"));
}

TEST_CASE("a file above the size limit is refused with the limit and the file named", "[io][input_file]") {
  const std::string path = std::to_string(::getpid()) + "_big.txt";
  std::ofstream(path) << std::string(2000, 'x');
  CHECK_THAT(errorOf([&] { readInputFile(path, "floe file", 1000); }),
             Contains(path) && Contains("2000 bytes") && Contains("limit"));
  CHECK(readInputFile(path, "floe file", 2000).size() == 2000);
  CHECK_THAT(errorOf([&] { readInputFile(path + ".missing", "floe file", 1000); }), Contains("cannot open"));
  std::remove(path.c_str());
  static_assert(kMaxMeshFileBytes == (std::uint64_t(1) << 30) && kMaxFloeFileBytes == (std::uint64_t(1) << 30));
}
