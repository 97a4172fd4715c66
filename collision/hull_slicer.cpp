#include "collision/hull_slicer.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace icetank {

namespace {
// Sec. 5.2.1 / Alg. 4: vertices closer than this to the plane are on it.
constexpr double kOnPlane_m = 1e-8;
// Sec. 5.2.1: a contour point closer than this to the previous one is not added.
constexpr double kMergePoints_m = 1e-12;
}  // namespace

SlicePlane SlicePlane::fromFrame(const Eigen::Vector3d& origin_m, const Eigen::Quaterniond& frame) {
  const Eigen::Matrix3d R = frame.normalized().toRotationMatrix();
  SlicePlane p;
  p.origin_m = origin_m;
  p.u = R.col(0);
  p.v = R.col(1);
  p.n = R.col(2);
  return p;
}

SlicePlane SlicePlane::horizontal(double z_m) {
  SlicePlane p;
  p.origin_m = Eigen::Vector3d(0, 0, z_m);
  return p;
}

void HullSection::clear() {
  points_m.clear();
  normals.clear();
  triangles.clear();
  loop_offset.assign(1, 0);
}

// The plane and its frame expressed in the body frame of the hull, where the mesh lives.
struct HullSlicer::PlaneInBody {
  Eigen::Vector3d origin, u, v, n;
  double distance(const Eigen::Vector3d& x) const {   // signed, snapped to 0 within kOnPlane_m
    const double s = n.dot(x - origin);
    return std::abs(s) < kOnPlane_m ? 0.0 : s;
  }
  Eigen::Vector2d inPlane(const Eigen::Vector3d& x) const { return {u.dot(x - origin), v.dot(x - origin)}; }
};

HullSlicer::HullSlicer(std::shared_ptr<const TriangleMesh> mesh) : mesh_(std::move(mesh)) {
  if (!mesh_ || mesh_->triangles.empty()) throw std::invalid_argument("HullSlicer: the fluid mesh has no triangles");
  const TriangleMesh& m = *mesh_;
  if (m.face_edges.size() != m.triangles.size())
    throw std::invalid_argument("HullSlicer: the fluid mesh has no connectivity map (call buildConnectivity)");
  // The walk needs a closed, consistently oriented mesh: every edge has two faces that run it in opposite
  // directions. Check once here so that a walk can never run off the mesh.
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    const TriangleMesh::Edge& ed = m.edges[e];
    const std::string name = "edge " + std::to_string(e) + " (vertices " + std::to_string(ed.v0) + ", " +
                             std::to_string(ed.v1) + ")";
    if (ed.face0 < 0 || ed.face1 < 0)
      throw std::invalid_argument("HullSlicer: the fluid mesh is not closed: " + name + " has one face");
    auto forward = [&](std::int32_t f) {
      const auto& t = m.triangles[static_cast<std::size_t>(f)];
      for (int k = 0; k < 3; ++k)
        if (t[k] == ed.v0 && t[(k + 1) % 3] == ed.v1) return true;
      return false;
    };
    if (forward(ed.face0) == forward(ed.face1))
      throw std::invalid_argument("HullSlicer: the fluid mesh is not consistently oriented at " + name +
                                  ": faces " + std::to_string(ed.face0) + " and " + std::to_string(ed.face1));
  }
  face_normals_.resize(m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    const Eigen::Vector3d c = (m.vertices_m[t[1]] - m.vertices_m[t[0]]).cross(m.vertices_m[t[2]] - m.vertices_m[t[0]]);
    const double len = c.norm();
    face_normals_[f] = len > 0 ? Eigen::Vector3d(c / len) : Eigen::Vector3d::Zero();
  }
  Eigen::Vector3d lo = m.vertices_m[0], hi = m.vertices_m[0];
  for (const auto& x : m.vertices_m) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  center_m_ = 0.5 * (lo + hi);
  bounding_radius_m_ = 0.5 * (hi - lo).norm();
  // Float vertices are off by at most 2^-24 of their magnitude; the query sphere grows by a generous multiple.
  query_margin_m_ = 1e-6 * (lo.cwiseAbs().cwiseMax(hi.cwiseAbs())).maxCoeff() + 1e-9;
  device_ = std::make_shared<detail::EmbreeDevice>();
  scene_ = std::make_unique<detail::EmbreeTriangleScene>(device_, m.vertices_m, m.triangles);
}

SliceFootprint HullSlicer::wholeHullFootprint(const Eigen::Vector3d& body_position_m,
                                              const Eigen::Quaterniond& body_orientation,
                                              const SlicePlane& plane) const {
  SliceFootprint f;
  f.center_m = plane.toPlane(body_position_m + body_orientation * center_m_);
  f.radius_m = bounding_radius_m_ * (1 + 1e-9) + query_margin_m_;
  return f;
}

void HullSlicer::slice(const Eigen::Vector3d& body_position_m, const Eigen::Quaterniond& body_orientation,
                       const SlicePlane& plane, const SliceFootprint& footprint, HullSection& out,
                       SliceScratch& scratch) const {
  const Eigen::Quaterniond q = body_orientation.normalized();
  const Eigen::Quaterniond qi = q.conjugate();
  const PlaneInBody p{qi * (plane.origin_m - body_position_m), qi * plane.u, qi * plane.v, qi * plane.n};
  const Eigen::Vector3d center_body = p.origin + footprint.center_m.x() * p.u + footprint.center_m.y() * p.v;
  const double radius = footprint.radius_m + query_margin_m_;

  std::vector<std::uint32_t>& cand = scratch.candidates;
  cand.clear();
  scene_->trianglesNearSphere(center_body, radius, cand);
  std::sort(cand.begin(), cand.end());
  cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  // Exact test in double precision: keep a triangle if it crosses the plane and its crossing segment comes
  // within the footprint circle.
  const TriangleMesh& m = *mesh_;
  std::size_t w = 0;
  for (const std::uint32_t f : cand) {
    const auto& t = m.triangles[f];
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = p.distance(m.vertices_m[t[k]]);
    Eigen::Vector2d ends[2];
    int n_ends = 0;
    for (int k = 0; k < 3 && n_ends < 2; ++k) {
      const int k1 = (k + 1) % 3;
      if ((s[k] >= 0) == (s[k1] >= 0)) continue;
      const Eigen::Vector3d& a = m.vertices_m[t[k]];
      const Eigen::Vector3d& b = m.vertices_m[t[k1]];
      ends[n_ends++] = p.inPlane(a + (s[k] / (s[k] - s[k1])) * (b - a));
    }
    if (n_ends < 2) continue;
    const Eigen::Vector2d d = ends[1] - ends[0];
    const double len2 = d.squaredNorm();
    double tt = len2 > 0 ? (footprint.center_m - ends[0]).dot(d) / len2 : 0.0;
    tt = std::clamp(tt, 0.0, 1.0);
    if ((ends[0] + tt * d - footprint.center_m).norm() <= radius) cand[w++] = f;
  }
  cand.resize(w);
  walkLoops(p, q, out, scratch);
}

void HullSlicer::sliceBruteForce(const Eigen::Vector3d& body_position_m, const Eigen::Quaterniond& body_orientation,
                                 const SlicePlane& plane, HullSection& out, SliceScratch& scratch) const {
  const Eigen::Quaterniond q = body_orientation.normalized();
  const Eigen::Quaterniond qi = q.conjugate();
  const PlaneInBody p{qi * (plane.origin_m - body_position_m), qi * plane.u, qi * plane.v, qi * plane.n};
  const TriangleMesh& m = *mesh_;
  std::vector<std::uint32_t>& cand = scratch.candidates;
  cand.clear();
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    const bool a0 = p.distance(m.vertices_m[t[0]]) >= 0;
    const bool a1 = p.distance(m.vertices_m[t[1]]) >= 0;
    const bool a2 = p.distance(m.vertices_m[t[2]]) >= 0;
    if (a0 != a1 || a1 != a2) cand.push_back(static_cast<std::uint32_t>(f));
  }
  walkLoops(p, q, out, scratch);
}

// Fig. 17 with the connectivity map: from a seed triangle, leave through the edge whose corners go from below
// to above in the triangle's winding order, enter the neighbour across it, repeat until the seed comes back.
// With outward (counter-clockwise) winding this direction is n_plane x n_face, i.e. counter-clockwise around
// the hull seen from above the plane. Each intersection point is computed from the edge's own vertex order
// (v0 < v1), so the same edge always gives the same bits whichever way a walk crosses it.
void HullSlicer::walkLoops(const PlaneInBody& p, const Eigen::Quaterniond& q, HullSection& out,
                           SliceScratch& scratch) const {
  const TriangleMesh& m = *mesh_;
  const std::vector<std::uint32_t>& cand = scratch.candidates;
  scratch.covered.assign(cand.size(), 0);
  HullSection& raw = scratch.raw;
  raw.clear();
  scratch.loops.clear();

  auto edgePoint = [&](std::uint32_t e) {
    const TriangleMesh::Edge& ed = m.edges[e];
    const Eigen::Vector3d& a = m.vertices_m[ed.v0];
    const Eigen::Vector3d& b = m.vertices_m[ed.v1];
    const double sa = p.distance(a), sb = p.distance(b);
    return p.inPlane(a + (sa / (sa - sb)) * (b - a));   // Alg. 4 (sa, sb of opposite sides, sa != sb)
  };
  // The edge (global index) through which the walk leaves triangle f: corner k below, corner k+1 above.
  auto exitEdge = [&](std::uint32_t f) -> std::int64_t {
    const auto& t = m.triangles[f];
    bool above[3];
    for (int k = 0; k < 3; ++k) above[k] = p.distance(m.vertices_m[t[k]]) >= 0;
    for (int k = 0; k < 3; ++k)
      if (!above[k] && above[(k + 1) % 3]) return m.face_edges[f][k];
    return -1;
  };
  auto entryEdge = [&](std::uint32_t f) -> std::int64_t {
    const auto& t = m.triangles[f];
    bool above[3];
    for (int k = 0; k < 3; ++k) above[k] = p.distance(m.vertices_m[t[k]]) >= 0;
    for (int k = 0; k < 3; ++k)
      if (above[k] && !above[(k + 1) % 3]) return m.face_edges[f][k];
    return -1;
  };
  auto markCovered = [&](std::uint32_t f) {
    const auto it = std::lower_bound(cand.begin(), cand.end(), f);
    if (it != cand.end() && *it == f) scratch.covered[static_cast<std::size_t>(it - cand.begin())] = 1;
  };

  for (std::size_t c = 0; c < cand.size(); ++c) {
    if (scratch.covered[c]) continue;
    const std::uint32_t seed = cand[c];
    const std::int64_t seed_entry = entryEdge(seed);
    if (seed_entry < 0) continue;   // not crossing (cannot happen for a filtered candidate)
    const std::uint32_t begin = static_cast<std::uint32_t>(raw.points_m.size());
    std::uint32_t min_tri = seed;
    std::uint32_t f = seed;
    std::int64_t entry = seed_entry;
    for (std::size_t steps = 0; steps <= m.triangles.size(); ++steps) {
      markCovered(f);
      min_tri = std::min(min_tri, f);
      raw.points_m.push_back(edgePoint(static_cast<std::uint32_t>(entry)));
      raw.normals.push_back(face_normals_[f]);
      raw.triangles.push_back(f);
      const std::int64_t exit = exitEdge(f);
      assert(exit >= 0 && "a triangle entered through a crossing edge has a second one (closed, oriented mesh)");
      const TriangleMesh::Edge& ed = m.edges[static_cast<std::size_t>(exit)];
      f = static_cast<std::uint32_t>(ed.face0 == static_cast<std::int32_t>(f) ? ed.face1 : ed.face0);
      entry = exit;
      if (f == seed) break;
    }
    scratch.loops.push_back({begin, static_cast<std::uint32_t>(raw.points_m.size()) - begin, min_tri});
  }

  // Emit loops ordered by their lowest triangle, each rotated to start there, then merge close points:
  // the result does not depend on which seed a walk started from (Embree and brute force agree bit for bit).
  std::sort(scratch.loops.begin(), scratch.loops.end(),
            [](const SliceScratch::Loop& a, const SliceScratch::Loop& b) { return a.min_triangle < b.min_triangle; });
  out.clear();
  for (const SliceScratch::Loop& L : scratch.loops) {
    std::uint32_t start = 0;
    while (raw.triangles[L.begin + start] != L.min_triangle) ++start;
    const std::size_t out_begin = out.points_m.size();
    for (std::uint32_t k = 0; k < L.count; ++k) {
      const std::uint32_t r = L.begin + (start + k) % L.count;
      const Eigen::Vector2d& x = raw.points_m[r];
      if (out.points_m.size() > out_begin && (x - out.points_m.back()).norm() < kMergePoints_m) {
        // The previous point's segment has zero length: the previous point takes over this segment's face.
        out.normals.back() = q * raw.normals[r];
        out.triangles.back() = raw.triangles[r];
        continue;
      }
      out.points_m.push_back(x);
      out.normals.push_back(q * raw.normals[r]);
      out.triangles.push_back(raw.triangles[r]);
    }
    // Closing segment of zero length: drop the last point (its segment ends where the first starts).
    while (out.points_m.size() > out_begin + 1 &&
           (out.points_m.back() - out.points_m[out_begin]).norm() < kMergePoints_m) {
      out.points_m.pop_back();
      out.normals.pop_back();
      out.triangles.pop_back();
    }
    if (out.points_m.size() - out_begin < 3) {   // a plane touching a vertex or an edge: no area
      out.points_m.resize(out_begin);
      out.normals.resize(out_begin);
      out.triangles.resize(out_begin);
      continue;
    }
    out.loop_offset.push_back(static_cast<std::uint32_t>(out.points_m.size()));
  }
}

}  // namespace icetank
