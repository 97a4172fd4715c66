#pragma once
// Mesh–plane slicing of the vessel's fluid mesh (Metrikin 2014, Sec. 5.2.1, Fig. 17 and Alg. 4): the closed
// contours where a plane (the top face of an ice floe or of the level ice) cuts the hull, one loop per closed
// piece of the section (several when thruster boxes cut the plane, Fig. 18), each point carrying the outward
// normal of the hull face its segment lies in.
//
// Finding the section: an Embree BVH over the mesh (built once, in the body frame) answers a point query with
// a sphere around the floe's footprint; the triangles it returns that cross the plane inside the footprint
// are the seeds. From each seed the contour is walked through the edge–face connectivity map until it closes,
// so every loop is the WHOLE closed section curve of that hull piece, not only the part under the floe.
// rtcPointQuery was chosen over rtcCollide with a footprint user geometry because one query per floe maps
// directly onto the per-floe parallel loop of the crushing constraint and needs no second scene per step.
//
// Robustness (replaces the two guards of Alg. 4 by one consistent rule): a vertex within 1e-8 m of the plane
// counts as on it, and a vertex on the plane counts as above it. Every vertex is then strictly above or below,
// each triangle has zero or two crossing edges, and the walk is a proper closed curve on a closed, oriented
// mesh; an edge lying in the plane never crosses it (Alg. 4's second guard). Consecutive points closer than
// 1e-12 m are merged (Sec. 5.2.1). Loops follow the mesh winding: outer boundaries come out counter-clockwise
// seen from the plane normal, holes (a moonpool) clockwise, so signed areas add up to the section area.
#include "collision/detail/embree_scene.hpp"
#include "kernels/geometry/triangle_mesh.hpp"
#include "kernels/world/rigid_body.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <vector>

namespace icetank {

// A plane with an in-plane frame, all in the world frame: origin, unit axes u and v, normal n = u x v.
struct SlicePlane {
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v = Eigen::Vector3d::UnitY(), n = Eigen::Vector3d::UnitZ();

  // The plane z' = 0 of a frame with origin `origin_m` and orientation `frame` (body -> world): u, v, n are
  // the frame's x, y, z axes. For a floe's top face pass its centre + R (0, 0, h/2) and its orientation.
  static SlicePlane fromFrame(const Eigen::Vector3d& origin_m, const Eigen::Quaterniond& frame);
  // Horizontal plane z = z_m with the world axes (level ice).
  static SlicePlane horizontal(double z_m);

  Eigen::Vector2d toPlane(const Eigen::Vector3d& world_m) const {   // in-plane coordinates [m]
    const Eigen::Vector3d d = world_m - origin_m;
    return {d.dot(u), d.dot(v)};
  }
  Eigen::Vector3d toWorld(const Eigen::Vector2d& p_m) const { return origin_m + p_m.x() * u + p_m.y() * v; }
};

// The region of the plane that matters to one query: a circle in in-plane coordinates.
struct SliceFootprint {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = 0;
};

// Section loops in one flat buffer (count/offset layout). Point k of a loop carries the data of the segment
// from point k to point k+1 (the last point's segment closes the loop).
struct HullSection {
  std::vector<Eigen::Vector2d> points_m;      // in-plane coordinates of the plane that was sliced
  std::vector<Eigen::Vector3d> normals;       // world frame, unit outward normal of the segment's hull face
  std::vector<std::uint32_t> triangles;       // mesh triangle the segment lies in
  std::vector<std::uint32_t> loop_offset{0};  // loops + 1 entries into the arrays above

  std::size_t loopCount() const { return loop_offset.size() - 1; }
  std::uint32_t loopSize(std::size_t loop) const { return loop_offset[loop + 1] - loop_offset[loop]; }
  void clear();
};

// Reusable work space of one query (keeps slicing free of allocations once its vectors have grown).
struct SliceScratch {
  std::vector<std::uint32_t> candidates;   // crossing triangles found in the footprint, sorted
  std::vector<char> covered;               // per candidate: already on a walked loop
  HullSection raw;                         // loops before merging close points
  struct Loop { std::uint32_t begin, count, min_triangle; };
  std::vector<Loop> loops;
};

// Built once per fluid mesh; const queries are thread safe (each with its own scratch and output).
class HullSlicer {
 public:
  // Checks that the mesh is closed and consistently oriented (std::invalid_argument naming the first bad
  // edge otherwise) and builds the Embree BVH (detail::EmbreeError if Embree fails).
  explicit HullSlicer(std::shared_ptr<const TriangleMesh> mesh_body_m);

  // Loops of the section of the hull at pose (body_position_m, body_orientation: body -> world) with `plane`
  // that pass through `footprint`, ordered by their lowest triangle index, each starting at that triangle.
  void slice(const Eigen::Vector3d& body_position_m, const Eigen::Quaterniond& body_orientation,
             const SlicePlane& plane, const SliceFootprint& footprint, HullSection& out, SliceScratch& scratch) const;
  // The same with the body's current pose.
  void slice(const RigidBody& body, const SlicePlane& plane, const SliceFootprint& footprint, HullSection& out,
             SliceScratch& scratch) const {
    slice(body.position_m, body.orientation, plane, footprint, out, scratch);
  }
  // Every loop of the section, found by testing every triangle (the test oracle and benchmark baseline);
  // the same points as slice() with a footprint that covers the hull.
  void sliceBruteForce(const Eigen::Vector3d& body_position_m, const Eigen::Quaterniond& body_orientation,
                       const SlicePlane& plane, HullSection& out, SliceScratch& scratch) const;
  // A footprint that covers the whole hull on `plane` (for the level ice, whose sheet is larger than the hull).
  SliceFootprint wholeHullFootprint(const Eigen::Vector3d& body_position_m, const Eigen::Quaterniond& body_orientation,
                                    const SlicePlane& plane) const;

  const TriangleMesh& mesh() const { return *mesh_; }
  double boundingRadius_m() const { return bounding_radius_m_; }   // of the mesh about its AABB centre

 private:
  struct PlaneInBody;
  void walkLoops(const PlaneInBody& p, const Eigen::Quaterniond& body_orientation, HullSection& out,
                 SliceScratch& scratch) const;

  std::shared_ptr<const TriangleMesh> mesh_;
  std::vector<Eigen::Vector3d> face_normals_;   // body frame, unit (zero for degenerate triangles)
  Eigen::Vector3d center_m_ = Eigen::Vector3d::Zero();
  double bounding_radius_m_ = 0;
  double query_margin_m_ = 0;                   // covers Embree's single-precision vertices
  std::shared_ptr<const detail::EmbreeDevice> device_;
  std::unique_ptr<detail::EmbreeTriangleScene> scene_;
};

}  // namespace icetank
