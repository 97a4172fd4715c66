#pragma once
// Parametric hulls: a closed fluid mesh (buoyancy, drag, slicing at the floes' top planes) and a compound of
// convex collision pieces for each of five hull forms (issue 6 "Vessels").
//
// Mesh frame: x forward, y to port, z up; origin at midship on the centreline at the design waterline, so
// z = 0 is the waterline, the keel is at z = -draft and the deck at z = depth - draft.
//
// Fluid meshes are closed, wound outward (counter-clockwise seen from outside) and free of degenerate
// triangles; every generator checks this with checkClosedMesh and throws std::logic_error if it fails (a bug).
// Collision pieces are convex BY CONSTRUCTION: the fluid mesh is cut into slabs by planes x = const and each
// piece is the convex hull (CGAL) of the slab's mesh vertices and of the mesh edges' crossings with its two
// planes, so every piece covers its slab of the hull. For the convex forms (box, ship, cylinder, cone) the
// pieces are the exact slabs; for the Wigley hull, whose sections are not convex near the ends, they cover
// it with a small excess volume (collision_volume_m3 - fluid_volume_m3; see docs/hulls.md).
//
// Bad parameters throw InputError naming the parameter and the accepted range.
#include "kernels/geometry/triangle_mesh.hpp"

#include <string>
#include <utility>
#include <vector>

namespace icetank {

struct HullMeshes {
  TriangleMesh fluid;                         // closed, outward, connectivity built
  std::vector<ConvexPolyhedron> collision;    // convex pieces named "piece_0", "piece_1", ... (aft to fore)
  double fluid_volume_m3 = 0;                 // enclosed by the fluid mesh (waterline to deck included)
  double collision_volume_m3 = 0;             // sum of the pieces' volumes (>= fluid_volume_m3)
  double displacement_m3 = 0;                 // fluid mesh volume below the design waterline z = 0
  std::string description;                    // one line: form and parameters
};

// Options of the ship hull beyond the main dimensions.
struct ShipHullOptions {
  double stern_length_fraction = 0.15;   // length of the stern taper / length
  double transom_beam_fraction = 0.7;    // transom breadth / beam
  int bow_pieces = 4;                    // collision slabs over the bow
};

// Rectangular barge: length x beam, flat bottom at -draft, deck at depth - draft. One collision piece.
HullMeshes makeBoxHull(double length_m, double beam_m, double draft_m, double depth_m);

// Icebreaking ship: a wedge bow whose stem slopes at stem_angle_deg to the horizontal (the centreline profile
// runs aft going down) with the waterline entrance half-angle alpha; parallel mid-body with vertical sides and
// a flat bottom; a stern tapering to a transom. length_m is the waterline length (transom to stem at z = 0).
HullMeshes makeShipHull(double length_m, double beam_m, double draft_m, double depth_m, double stem_angle_deg,
                        double waterline_entrance_half_angle_deg, const ShipHullOptions& options = {});

// Wigley hull y = B/2 (1 - (2x/L)^2)(1 - (z/T)^2) below the waterline, vertical topsides above it; n_x
// intervals along the length, n_z below the waterline; collision_pieces slabs along x (n_x must be a multiple).
// Its displacement tends to 4/9 L B T as n_x, n_z grow.
HullMeshes makeWigleyHull(double length_m, double beam_m, double draft_m, double depth_m, int n_x = 40, int n_z = 10,
                          int collision_pieces = 10);

// Vertical circular cylinder (a polygon of n_segments sides, vertices on the circle). One collision piece.
HullMeshes makeCylinderHull(double radius_m, double draft_m, double depth_m, int n_segments = 32);

// Downward-breaking cone (Kulluk-like): a frustum whose wall slopes at cone_angle_deg to the horizontal and
// narrows downwards, radius waterline_radius_m at z = 0 (keel radius r_w - draft / tan(angle) > 0).
HullMeshes makeConeHull(double waterline_radius_m, double cone_angle_deg, double draft_m, double depth_m,
                        int n_segments = 32);

// Any of the above by name ("box", "ship", "wigley", "cylinder", "cone") with named parameters such as
// {"length_m", 80}; unknown names and missing required ones give InputError (`source` names the input).
HullMeshes makeHullByName(const std::string& type, const std::vector<std::pair<std::string, double>>& parameters,
                          const std::string& source = "");

// Cuts a closed mesh into convex pieces by the planes x = cuts[k] (ascending; outside the mesh they are
// ignored), each the convex hull of its slab (see the header comment). Coplanar hull facets are merged.
std::vector<ConvexPolyhedron> convexSlices(const TriangleMesh& mesh, const std::vector<double>& cuts_x_m);

// Volume [m^3] of a convex polyhedron (face fans, divergence theorem).
double convexVolume(const ConvexPolyhedron& piece);

// What checkClosedMesh found: every edge shared by exactly two faces, traversed once in each direction;
// positive enclosed volume; smallest triangle area.
struct MeshCheck {
  bool closed = false;                 // every edge has two faces
  bool consistently_oriented = false;  // neighbours traverse their shared edge in opposite directions
  double volume_m3 = 0;                // signed enclosed volume (> 0: outward)
  double min_triangle_area_m2 = 0;
  bool ok() const { return closed && consistently_oriented && volume_m3 > 0 && min_triangle_area_m2 > 0; }
};
MeshCheck checkClosedMesh(const TriangleMesh& mesh);

// Wavefront OBJ output: the mesh ("v" and "f" lines, 1-based), or one object "o piece_k" per convex piece
// with its polygonal faces. Throws InputError when the file cannot be written.
void writeObj(const std::string& path, const TriangleMesh& mesh);
void writeCollisionObj(const std::string& path, const std::vector<ConvexPolyhedron>& pieces);

}  // namespace icetank
