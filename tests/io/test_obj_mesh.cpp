// OBJ meshes: loading, scaling, triangulation, the closed-mesh checks, convex collision pieces and
// `mesh inspect` reports, each defect with the file, the OBJ element and what is expected.
#include <catch2/catch.hpp>

#include "kernels/types/input_error.hpp"
#include "io/obj_mesh.hpp"
#include "kernels/mass_properties.hpp"

#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace icetank;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

std::string data(const std::string& name) { return std::string(ICETANK_TEST_DATA_DIR) + "/" + name; }

std::string fluidError(const std::string& path, double scale = 1.0) {
  try {
    loadFluidMesh(path, scale);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string pieceError(const std::string& path) {
  try {
    loadCollisionPieces(path, 1.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Writes `bytes` to a scratch file in the working directory and returns its path. The process id keeps the
// 1- and 2-thread runs of this suite, which CTest may start at the same time, off each other's files.
std::string scratch(const std::string& name, const std::string& bytes) {
  const std::string path = std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

}  // namespace

TEST_CASE("a quad cube scaled by lambda loads as twelve outward triangles with volume lambda^3",
          "[io][obj_mesh]") {
  const TriangleMesh m = loadFluidMesh(data("cube_quads.obj"), 2.0);
  CHECK(m.vertices_m.size() == 8);
  CHECK(m.triangles.size() == 12);
  CHECK(m.edges.size() == 18);   // Euler: V - E + F = 2
  for (const auto& e : m.edges) CHECK((e.face0 >= 0 && e.face1 >= 0));
  const auto p = computeMassProperties(m, 1.0);
  CHECK_THAT(p.volume_m3, WithinRel(8.0, 1e-14));
  CHECK_THAT(p.center_of_mass_m.x(), WithinRel(1.0, 1e-14));
}

TEST_CASE("non-convex polygonal faces are triangulated so that the L prism keeps its volume", "[io][obj_mesh]") {
  const TriangleMesh m = loadFluidMesh(data("l_prism.obj"), 1.0);
  CHECK(m.triangles.size() == 2 * 4 + 6 * 2);   // hexagons give 4 triangles each, quads 2
  CHECK_THAT(computeMassProperties(m, 1.0).volume_m3, WithinRel(3.0, 1e-14));
}

TEST_CASE("fluid mesh defects are refused naming the file, the OBJ element and what is expected",
          "[io][obj_mesh][errors]") {
  CHECK_THAT(fluidError(data("cube_open.obj")), Contains("cube_open.obj") && Contains("edge ") &&
                                                    Contains("open") && Contains("exactly two faces"));
  CHECK_THAT(fluidError(data("cube_nonmanifold.obj")),
             Contains("edge 1-2") && Contains("3 faces") && Contains("non-manifold"));
  CHECK_THAT(fluidError(data("cube_degenerate.obj")), Contains("face 7") && Contains("zero area"));
  CHECK_THAT(fluidError(data("cube_duplicate.obj")), Contains("face 7") && Contains("repeats face 2"));
  CHECK_THAT(fluidError(data("cube_flipped_face.obj")),
             Contains("inconsistent orientation") && Contains("flip face"));
  CHECK_THAT(fluidError(data("cube_inward.obj")), Contains("negative volume") && Contains("inward"));
  CHECK_THAT(fluidError(data("no_such_mesh.obj")), Contains("no_such_mesh.obj") && Contains("cannot open"));
  CHECK_THAT(fluidError(data("cube_quads.obj"), -1.0), Contains("scale") && Contains("> 0"));
}

TEST_CASE("garbage, empty and faceless files give an InputError, never a crash", "[io][obj_mesh][errors]") {
  std::string garbage;
  for (int i = 0; i < 600; ++i) garbage += static_cast<char>((i * 37 + 11) % 256);
  CHECK_THAT(fluidError(scratch("test_obj_garbage.obj", garbage)), Contains("binary data"));
  CHECK_THAT(fluidError(scratch("test_obj_empty.obj", "")), Contains("empty"));
  CHECK_THAT(fluidError(scratch("test_obj_text.obj", "hello world\nthis is not a mesh\n")), Contains("no faces"));
  CHECK_THAT(fluidError(scratch("test_obj_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")),
             Contains("face 1") && Contains("out of range"));
  // A coordinate that overflows on scaling (tinyobjloader itself never yields a non-finite number).
  CHECK_THAT(fluidError(scratch("test_obj_nan.obj", "v 0 0 10\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), 1e308),
             Contains("vertex 1") && Contains("finite"));
  CHECK_THAT(fluidError(scratch("test_obj_two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n")),
             Contains("fewer than 3"));
  for (const char* f : {"test_obj_garbage.obj", "test_obj_empty.obj", "test_obj_text.obj", "test_obj_index.obj",
                        "test_obj_nan.obj", "test_obj_two.obj"})
    std::remove((std::to_string(::getpid()) + "_" + f).c_str());
}

TEST_CASE("each OBJ group becomes one convex piece with coplanar triangles merged into polygons",
          "[io][obj_mesh][collision]") {
  const auto pieces = loadCollisionPieces(data("two_pieces.obj"), 1.0);
  REQUIRE(pieces.size() == 2);
  CHECK(pieces[0].name == "bow");
  CHECK(pieces[1].name == "stern");
  for (const auto& p : pieces) {
    CHECK(p.vertices_m.size() == 8);
    CHECK(p.face_normals.size() == 6);   // a box: six rectangles, not twelve triangles
    CHECK(p.edges.size() == 12);
    CHECK(p.face_vertex_offset.back() == 24);
    // Every vertex on or behind every outward face plane (the oracle of convexity).
    for (std::size_t f = 0; f < p.face_normals.size(); ++f)
      for (const auto& v : p.vertices_m) CHECK(p.face_normals[f].dot(v) - p.face_offsets_m[f] <= 1e-12);
  }
  CHECK_THAT(pieces[1].centroid_m.x(), WithinRel(4.0, 1e-14));
}

TEST_CASE("a non-convex collision piece is refused naming the piece", "[io][obj_mesh][collision][errors]") {
  CHECK_THAT(pieceError(data("l_prism.obj")), Contains("piece 'l_block'") && Contains("not convex"));
  CHECK_THAT(pieceError(scratch("test_obj_flat.obj", "g plate\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")),
             Contains("piece 'plate'") && Contains("flat"));
  std::remove((std::to_string(::getpid()) + "_test_obj_flat.obj").c_str());
}

TEST_CASE("mesh inspect reports defects and mass properties without throwing", "[io][obj_mesh][inspect]") {
  const MeshReport ok = inspectMesh(data("cube_quads.obj"), 1.0);
  CHECK(ok.readable);
  CHECK(ok.closed);
  CHECK(ok.consistently_oriented);
  CHECK(ok.defects.empty());
  CHECK_THAT(ok.volume_m3, WithinRel(1.0, 1e-14));
  CHECK_THAT(ok.principal_inertia_per_density_m5.x(), WithinRel(1.0 / 6.0, 1e-12));   // V (1 + 1) / 12
  REQUIRE(ok.pieces.size() == 1);
  CHECK(ok.pieces[0].convex);
  const MeshReport open = inspectMesh(data("cube_open.obj"), 1.0);
  CHECK(!open.closed);
  CHECK(open.defects.size() == 4);   // the four rim edges of the missing top
  const MeshReport missing = inspectMesh(data("no_such_mesh.obj"), 1.0);
  CHECK(!missing.readable);
  CHECK_THAT(formatMeshReport(missing), Contains("cannot open"));
  CHECK_THAT(formatMeshReport(open), Contains("closed: no"));
  const MeshReport l = inspectMesh(data("l_prism.obj"), 1.0);
  REQUIRE(l.pieces.size() == 1);
  CHECK(!l.pieces[0].convex);
}
