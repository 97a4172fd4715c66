#pragma once
// Wavefront OBJ in, as triangles that remember where they came from (internal to io/obj_mesh.cpp).
//
// tinyobjloader parses the file; this layer scales the vertices by lambda (Metrikin Sec. 4.1), welds
// vertices with bit-identical coordinates (exporters that write one vertex per face corner would otherwise
// look open), triangulates faces with more than three corners, and keeps for every triangle its OBJ face
// number and group/object, and for every vertex its OBJ number, so that each defect can be reported in the
// numbering the user sees in the file.
#include "kernels/geometry/triangle_mesh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace icetank::detail {

struct ObjTriangles {
  TriangleMesh mesh;                         // welded, scaled vertices; triangles as written (no connectivity)
  std::vector<std::uint32_t> obj_vertex;     // per welded vertex: its first OBJ vertex number (from 1)
  std::vector<std::uint32_t> obj_face;       // per triangle: the OBJ face (from 1) it came from
  std::vector<std::uint32_t> piece;          // per triangle: index into piece_names
  std::vector<std::string> piece_names;      // OBJ object/group names in file order ("piece N" when unnamed)
  std::size_t obj_vertex_count = 0;          // `v` lines
  std::size_t obj_face_count = 0;            // `f` lines with at least 3 corners
  std::vector<std::string> warnings;         // tinyobjloader warnings that were not turned into errors
};

// Reads and triangulates an OBJ file with vertices multiplied by scale (> 0). Throws InputError for a
// missing or unreadable file, text that is not OBJ, a face with fewer than three corners, a vertex index out
// of range, a non-finite coordinate, a file without faces, or a bad scale.
ObjTriangles readObjTriangles(const std::string& path, double scale);

// 1-based OBJ vertex number of welded vertex v, for messages.
inline std::uint32_t objVertexNumber(const ObjTriangles& obj, std::uint32_t v) { return obj.obj_vertex[v]; }

}  // namespace icetank::detail
