// The readers' one number parser (io/detail/text_number.hpp) and its use in every reader: a value that is not
// a finite decimal number filling its whole field is an error naming the file, the line or element and the
// field, never a silent 0 or a number cut short (issue 15, item 3).
#include <catch2/catch.hpp>

#include "io/detail/text_number.hpp"
#include "io/floe_file.hpp"
#include "kernels/types/input_error.hpp"
#include "io/obj_mesh.hpp"
#include "io/scenario_reader.hpp"

#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <unistd.h>

using namespace icetank;
using Catch::Matchers::Contains;

namespace {

// What a careless or hostile user writes where a number belongs.
const std::vector<std::string> kBadNumbers = {"nan", "NaN", "inf", "-inf", "Infinity", "abc", "0x10", "1e",
                                              "1e-999", "4.9e-324", "1e999", "1,9", "5abc", "1e+", "--1", "."};

std::string scratch(const std::string& name, const std::string& bytes) {
  const std::string path = std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kCube =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

}  // namespace

TEST_CASE("the shared parser accepts plain decimals and rejects every non-finite, partial or underflowing text",
          "[io][numbers]") {
  double v = 0;
  for (const char* good : {"1", "+1e-3", "-0", ".5", "5.", " 2.5 ", "1E3", "2.2250738585072014e-308"}) {
    INFO(good);
    CHECK(detail::parseFiniteDouble(good, v));
  }
  CHECK(detail::parseFiniteDouble("0e-999", v));   // zero written with a large exponent is still zero
  CHECK(v == 0);
  for (const auto& bad : kBadNumbers) {
    INFO(bad);
    CHECK_FALSE(detail::parseFiniteDouble(bad, v));
  }
  CHECK_FALSE(detail::parseFiniteDouble("", v));
}

TEST_CASE("an OBJ vertex coordinate that is not a finite number names the file, line and field", "[io][numbers]") {
  for (const auto& bad : kBadNumbers) {
    INFO(bad);
    const std::string text = std::string(kCube).replace(std::string(kCube).find("v 1 0 0"), 7, "v 1 " + bad + " 0");
    const std::string path = scratch("bad_number.obj", text);
    const std::string e = errorOf([&] { loadFluidMesh(path, 1.0); });
    CHECK_THAT(e, Contains(path) && Contains("line 2") && Contains("field 2") && Contains("finite decimal number"));
  }
  const std::string good = scratch("good_cube.obj", kCube);
  CHECK(errorOf([&] { loadFluidMesh(good, 1.0); }).empty());
}

TEST_CASE("an empty OBJ field, a short vertex line and a bad face index are errors, not zeros", "[io][numbers]") {
  const std::string two = scratch("two_coords.obj", std::string(kCube).replace(0, 7, "v 0 0"));
  CHECK_THAT(errorOf([&] { loadFluidMesh(two, 1.0); }), Contains("line 1") && Contains("has 2 numbers"));
  const std::string face = scratch("bad_face.obj", std::string(kCube) + "f 1 2x 3\n");
  CHECK_THAT(errorOf([&] { loadFluidMesh(face, 1.0); }), Contains("line 15") && Contains("corner 2"));
  const std::string zero = scratch("zero_face.obj", std::string(kCube) + "f 0 1 2\n");
  CHECK_THAT(errorOf([&] { loadFluidMesh(zero, 1.0); }), Contains("line 15") && Contains("non-zero"));
  const std::string normal = scratch("bad_normal.obj", std::string(kCube) + "vn 0 0 nan\n");
  CHECK_THAT(errorOf([&] { loadFluidMesh(normal, 1.0); }), Contains("line 15") && Contains("vn"));
  const std::string slashes = scratch("slashes.obj", std::string(kCube) + "vt 0 0\nvn 0 0 1\nf 1/1/1 2//1 3/1\n");
  CHECK(errorOf([&] { loadFluidMesh(slashes, 1.0); }).find("not v, v/vt") == std::string::npos);
}

TEST_CASE("a floe-file value that is not a finite number names the line and what was expected", "[io][numbers]") {
  for (const auto& bad : kBadNumbers) {
    INFO(bad);
    const std::string outline = "0 0  2 0  2 " + bad + "  0 1\n";
    CHECK_THAT(errorOf([&] { readFloeText(outline, "f.floes", FloeFileDefaults{}); }),
               Contains("f.floes: line 1") && Contains("'" + bad.substr(0, 40) + "'"));
    const std::string keyword = "0 0  2 0  2 1  0 1 thickness_m " + bad + "\n";
    CHECK_THAT(errorOf([&] { readFloeText("\n" + keyword, "f.floes", FloeFileDefaults{}); }),
               Contains("f.floes: line 2"));
  }
}

TEST_CASE("a scenario value that underflows to a subnormal is refused by the XML reader", "[io][numbers]") {
  const std::string xml =
      "<scenario><scene><ice_field kind=\"random\"><d_min_m>4.9e-324</d_min_m></ice_field></scene></scenario>";
  CHECK_THAT(errorOf([&] { readScenarioText(xml, "s.xml", "."); }),
             Contains("/scenario/scene/ice_field/d_min_m") && Contains("is not a number"));
}
