#pragma once
// One convex collision piece from an OBJ object/group (internal to io/obj_mesh.cpp).
//
// As in Metrikin Sec. 4.1 the piece is treated as the point cloud of its unique vertices; its convex hull
// (CGAL convex_hull_3) gives the shape, and coplanar hull triangles are merged into the planar polygonal
// faces the narrow phase wants (makeConvexPolyhedron). A piece that differs from its hull (a vertex or a
// face lies inside the hull by more than a tolerance) is not convex and is refused: the paper's manual
// convex decomposition is the user's job, and silently taking the hull would change the hull form.
#include "kernels/geometry/triangle_mesh.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace icetank::detail {

struct PieceProblem {
  std::string element;   // "piece 'bow'"
  std::string message;   // "" when the piece is fine
};

// Hull of `points` [m] as a ConvexPolyhedron named `name`, or the problem that prevents it. `triangles`
// index into `points` (the piece's own faces); `vertex_number`/`face_number` give the OBJ numbers for
// messages (same length as points/triangles).
PieceProblem buildConvexPiece(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::vector<std::uint32_t>& vertex_number,
                              const std::vector<std::uint32_t>& face_number, const std::string& name,
                              ConvexPolyhedron& out);

}  // namespace icetank::detail
