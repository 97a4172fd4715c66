// Careless and hostile scenario input (issue 15): run lengths beyond the step limit, repeated attributes,
// output directories that are the filesystem root, a kernel folder or a file, and directories given where a
// file is expected. Each is refused with an InputError that names the file, the element and what is expected.
#include <catch2/catch.hpp>

#include "io/floe_file.hpp"
#include "kernels/types/input_error.hpp"
#include "io/obj_mesh.hpp"
#include "io/output_directory.hpp"
#include "io/scenario_reader.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace icetank;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

// The InputError that reading `xml` throws, as "element: message" ("" when none is thrown).
std::string errorOf(const std::string& xml) {
  try {
    readScenarioText(xml, "case.xml", ".");
  } catch (const InputError& e) {
    CHECK(e.file() == "case.xml");
    return e.element() + ": " + e.what();
  }
  return "";
}

std::string simulation(const std::string& body) { return "<scenario><simulation>" + body + "</simulation></scenario>"; }

std::string outputDirectory(const std::string& dir) {
  return "<scenario><output><directory>" + dir + "</directory></output></scenario>";
}

// A fresh folder under the system temp directory for one test case (per process: CTest may run the 1- and
// 2-thread variants at once).
fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("icetank_limits_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

}  // namespace

TEST_CASE("a duration of more than 10^9 time steps is refused, never turned into 1 step", "[io][scenario][errors]") {
  // 30 s / 4.9e-324 s is infinite; 1e300 / 1e-300 overflows; both used to give 1 step. A subnormal time step
  // is now refused by the strict number parser already (io/detail/text_number.hpp), before the step count.
  CHECK_THAT(errorOf(simulation("<time_step_s>4.9e-324</time_step_s><duration_s>30</duration_s>")),
             Contains("/scenario/simulation/time_step_s") && Contains("4.9e-324"));
  for (const char* dt : {"1e-300", "1e-8"}) {
    const std::string e = errorOf(simulation(std::string("<time_step_s>") + dt + "</time_step_s><duration_s>30</duration_s>"));
    CHECK_THAT(e, Contains("/scenario/simulation/duration_s: "));
    CHECK_THAT(e, Contains("more than the limit of 1000000000 steps"));
    CHECK_THAT(e, Contains("expected a shorter duration_s or a longer time_step_s"));
  }
  CHECK_THAT(errorOf(simulation("<time_step_s>1e-300</time_step_s><duration_s>1e300</duration_s>")),
             Contains("limit of 1000000000 steps"));
  CHECK_THAT(errorOf(simulation("<steps>1000000001</steps>")), Contains("/scenario/simulation/steps"));
  CHECK_THAT(errorOf(simulation("<steps>99999999999999999999</steps>")), Contains("/scenario/simulation/steps"));
}

TEST_CASE("run lengths up to the limit give duration_s / time_step_s steps, rounded", "[io][scenario]") {
  auto steps = [](const std::string& body) { return readScenarioText(simulation(body), "case.xml", ".").simulation.steps; };
  CHECK(steps("<time_step_s>0.01</time_step_s><duration_s>30</duration_s>") == 3000);
  CHECK(steps("<time_step_s>0.001</time_step_s><duration_s>1e6</duration_s>") == 1000000000);
  CHECK(steps("<time_step_s>0.01</time_step_s><duration_s>0.001</duration_s>") == 1);   // under half a step
  CHECK(steps("<steps>1000000000</steps>") == 1000000000);
}

TEST_CASE("a repeated attribute is refused naming the file, the element and the attribute", "[io][scenario][errors]") {
  const std::string hull = errorOf(
      "<scenario><scene><vessel><builtin_hull type=\"box\" type=\"ship\"/><initial_position_m x=\"10\"/></vessel>"
      "</scene></scenario>");
  CHECK_THAT(hull, Contains("/scenario/scene/vessel/builtin_hull@type: "));
  CHECK_THAT(hull, Contains("is given twice"));
  CHECK_THAT(errorOf("<scenario><scene><vessel><builtin_hull type=\"box\"/><initial_position_m x=\"10\" x=\"20\"/>"
                     "</vessel></scene></scenario>"),
             Contains("/scenario/scene/vessel/initial_position_m@x: "));
  CHECK_THAT(errorOf("<scenario a=\"1\" a=\"2\"/>"), Contains("/scenario@a: "));
  // On a distribution, where the attributes are read by name.
  CHECK_THAT(errorOf("<scenario><scene><ice><thickness_m dist=\"normal\" dist=\"uniform\" mean=\"1\" std=\"0.1\"/>"
                     "</ice></scene></scenario>"),
             Contains("/scenario/scene/ice/thickness_m@dist: "));
}

TEST_CASE("an output directory that resolves to the filesystem root or a kernel folder is refused",
          "[io][scenario][errors]") {
  for (const char* dir : {"/", "//", "/./", "/..", "/tmp/..", "/../../"}) {
    const std::string e = errorOf(outputDirectory(dir));
    CHECK_THAT(e, Contains("/scenario/output/directory: "));
    CHECK_THAT(e, Contains("is the filesystem root"));
  }
  const fs::path d = scratch("root_link");
  fs::create_directory_symlink("/", d / "root");
  CHECK_THAT(outputDirectoryProblem((d / "root").string()), Contains("is the filesystem root"));
  for (const char* dir : {"/dev", "/proc/self", "/sys/kernel"}) CHECK_THAT(outputDirectoryProblem(dir), Contains("/dev, /proc or /sys"));
  CHECK(outputDirectoryProblem("/devices-are-not-dev") == "");
  CHECK(outputDirectoryProblem((d / "new" / "folder").string()) == "");   // created by the run
  CHECK(outputDirectoryProblem("icetank-out") == "");
  CHECK_THAT(errorOf(outputDirectory("")), Contains("is empty"));
  fs::remove_all(d);
}

TEST_CASE("an output directory that exists and is not a directory is refused", "[io][scenario][errors]") {
  const fs::path d = scratch("out_file");
  std::ofstream(d / "result.h5") << "x";
  const std::string e = errorOf(outputDirectory((d / "result.h5").string()));
  CHECK_THAT(e, Contains("/scenario/output/directory: "));
  CHECK_THAT(e, Contains("exists and is not a directory"));
  CHECK_THAT(outputDirectoryProblem("/dev/null"), Contains("/dev, /proc or /sys"));
  fs::remove_all(d);
}

TEST_CASE("a directory given as a mesh, floe or scenario file is named as a directory", "[io][errors]") {
  const fs::path d = scratch("dir_as_file");
  auto messageOf = [](auto&& read) {
    try {
      read();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string mesh = messageOf([&] { loadFluidMesh(d.string(), 1.0); });
  CHECK_THAT(mesh, Contains(d.string()));
  CHECK_THAT(mesh, Contains("is a directory; expected a Wavefront OBJ file"));
  CHECK_THAT(messageOf([&] { loadCollisionPieces(d.string(), 1.0); }), Contains("is a directory"));
  CHECK_THAT(messageOf([&] { readFloeFile(d.string(), FloeFileDefaults{}); }), Contains("is a directory; expected a floe file"));
  CHECK_THAT(messageOf([&] { readScenarioFile(d.string()); }), Contains("is a directory; expected a scenario XML file"));
  CHECK_THAT(formatMeshReport(inspectMesh(d.string(), 1.0)), Contains("is a directory"));   // icetank mesh inspect
  fs::remove_all(d);
}
