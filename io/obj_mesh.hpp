#pragma once
// Vessel meshes from Wavefront OBJ files (Metrikin Sec. 4.1): the closed fluid mesh that gives buoyancy,
// drag and mass properties, and the collision compound of convex pieces (one per OBJ object or group).
// Vertices are multiplied by the geometric scale lambda on load; faces with more than three corners are
// triangulated; every defect is an InputError naming the file and the OBJ face, edge, vertex or group.
#include "io/mesh_checks.hpp"
#include "kernels/geometry/triangle_mesh.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace icetank {

// Loads a fluid mesh scaled by `scale` (lambda, > 0), checks that it is closed, manifold, consistently and
// outwardly oriented without degenerate or duplicate triangles (io/mesh_checks.hpp), and builds its
// edge-face connectivity map. Throws InputError on the first defect.
TriangleMesh loadFluidMesh(const std::string& path, double scale);

// Loads the collision compound: each OBJ object/group is one convex piece, built from the hull of its
// vertices with coplanar triangles merged into polygonal faces. Throws InputError naming the piece if it is
// not convex (a vertex or face inside its hull by more than 1e-6 of its size), flat, or has < 4 vertices.
std::vector<ConvexPolyhedron> loadCollisionPieces(const std::string& path, double scale);

// What `icetank mesh inspect` prints: everything is filled as far as the file allows; nothing throws.
struct MeshReport {
  std::string path;
  double scale = 1;
  bool readable = false;                 // parsed as OBJ with at least one face
  std::string read_error;                // why not, when !readable
  std::size_t obj_vertices = 0, obj_faces = 0;   // `v` and `f` lines
  std::size_t vertices = 0, triangles = 0;       // after welding and triangulation
  Eigen::Vector3d bbox_min_m = Eigen::Vector3d::Zero(), bbox_max_m = Eigen::Vector3d::Zero();
  bool closed = false;                   // every edge has exactly two faces
  bool consistently_oriented = false;    // and each is walked once in each direction
  std::vector<MeshDefect> defects;       // of the whole file as one fluid mesh (at most 20)
  // Mass properties of the whole mesh (Sec. 4.1), meaningful when defects is empty.
  double volume_m3 = 0;
  Eigen::Vector3d center_of_volume_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d principal_inertia_per_density_m5 = Eigen::Vector3d::Zero();   // [kg m^2 per kg/m^3]
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();                 // columns, mesh frame
  struct Piece {
    std::string name;
    std::size_t triangles = 0;
    bool convex = false;
    std::string problem;                 // why it cannot be a collision piece ("" when convex)
    std::size_t hull_faces = 0;          // polygonal faces after merging coplanar triangles
  };
  std::vector<Piece> pieces;             // each OBJ object/group as a collision piece candidate
};

MeshReport inspectMesh(const std::string& path, double scale);

// The report as readable text (several lines), as `icetank mesh inspect` prints it.
std::string formatMeshReport(const MeshReport& report);

}  // namespace icetank
