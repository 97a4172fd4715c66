#pragma once
// Checks that a fluid mesh is a closed, consistently and outwardly oriented 2-manifold: the buoyancy and
// drag integrals (Sec. 5.3), the mass properties (Sec. 4.1) and the hull slicing (Sec. 5.2.1, Fig. 17) are
// only meaningful for such a mesh, and the slicing walks the edge-face map, which needs exactly two faces
// per edge. Each defect names the face, edge or vertex in the OBJ file's own numbering (from 1).
#include "kernels/geometry/triangle_mesh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace icetank {

struct MeshDefect {
  enum class Kind {
    IndexOutOfRange,          // a triangle names a vertex that does not exist
    NonFiniteVertex,          // NaN or infinite coordinate
    DegenerateTriangle,       // zero area (repeated or collinear corners)
    DuplicateTriangle,        // the same three vertices twice (either winding)
    OpenEdge,                 // an edge with one face: a hole in the surface
    NonManifoldEdge,          // an edge with more than two faces
    InconsistentOrientation,  // two faces use a shared edge in the same direction
    InwardOrientation,        // closed and consistent, but the volume is negative (wound clockwise)
    ZeroVolume                // closed and consistent, but encloses no volume
  } kind;
  std::string element;   // "face 12", "edge 3-7", "vertex 5" (OBJ numbering)
  std::string message;   // what is wrong and what is expected
};

// Maps from the mesh's indices to the numbers the user sees (OBJ numbering from 1). Null: index + 1.
struct MeshNumbering {
  const std::vector<std::uint32_t>* vertex_number = nullptr;   // per vertex
  const std::vector<std::uint32_t>* face_number = nullptr;     // per triangle
};

// All defects of a closed-mesh candidate, in a fixed order (per kind, then by index), at most max_defects.
std::vector<MeshDefect> findClosedMeshDefects(const TriangleMesh& mesh, const MeshNumbering& numbering = {},
                                              std::size_t max_defects = 20);

// Throws InputError(file, defect element, defect message) for the first defect of findClosedMeshDefects.
void requireClosedMesh(const TriangleMesh& mesh, const std::string& file, const MeshNumbering& numbering = {});

}  // namespace icetank
