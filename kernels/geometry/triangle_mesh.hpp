#pragma once
// Closed triangle meshes (the vessel's fluid mesh) and convex polyhedra (collision pieces).
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace icetank {

// A triangle mesh with the edge–face connectivity map the slicing step walks (Metrikin Sec. 5.2.1, Fig. 17):
// for every undirected edge its two vertices and its two adjacent faces; for every face its three edges.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;
  std::vector<std::array<std::uint32_t, 3>> triangles;   // counter-clockwise seen from outside

  struct Edge {
    std::uint32_t v0, v1;        // v0 < v1
    std::int32_t face0, face1;   // -1 where missing (an open mesh never gets this far: checks reject it)
  };
  std::vector<Edge> edges;
  std::vector<std::array<std::uint32_t, 3>> face_edges;   // edge k of face f joins corners k and (k+1)%3

  // Builds `edges` and `face_edges` from `triangles`. Returns false if an edge has more than two faces.
  bool buildConnectivity();
};

// A convex polyhedron for the narrow phase: vertices, outward face planes with their vertex loops
// (counter-clockwise seen from outside), and the unique edges.
struct ConvexPolyhedron {
  std::string name;                                   // OBJ object/group name, for error messages
  std::vector<Eigen::Vector3d> vertices_m;
  std::vector<Eigen::Vector3d> face_normals;          // unit, outward
  std::vector<double> face_offsets_m;                 // plane: n·x = offset
  std::vector<std::uint32_t> face_vertex_offset;      // faces+1 entries into face_vertices
  std::vector<std::uint32_t> face_vertices;
  std::vector<std::array<std::uint32_t, 2>> edges;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  double bounding_radius_m = 0;                       // about centroid_m
};

// Box centred at `center` with half extents `half` (axis aligned): used for walls and tests.
ConvexPolyhedron makeBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half, const std::string& name);

// Closed box mesh (12 triangles, outward winding).
TriangleMesh makeBoxMesh(const Eigen::Vector3d& center, const Eigen::Vector3d& half);

// Builds the face structure of a convex polyhedron from points on its hull and a list of planar polygonal
// faces given as vertex loops (counter-clockwise from outside). Fills normals, offsets, edges, centroid.
ConvexPolyhedron makeConvexPolyhedron(std::vector<Eigen::Vector3d> vertices,
                                      const std::vector<std::vector<std::uint32_t>>& faces, const std::string& name);

}  // namespace icetank
