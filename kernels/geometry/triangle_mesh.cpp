#include "kernels/geometry/triangle_mesh.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace icetank {

bool TriangleMesh::buildConnectivity() {
  edges.clear();
  face_edges.assign(triangles.size(), {0, 0, 0});
  // Sorted map keeps the edge numbering deterministic (no hash iteration order in results).
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> index;
  bool ok = true;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = triangles[f][k], b = triangles[f][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      auto [it, inserted] = index.emplace(std::make_pair(a, b), static_cast<std::uint32_t>(edges.size()));
      if (inserted) {
        edges.push_back({a, b, static_cast<std::int32_t>(f), -1});
      } else {
        Edge& e = edges[it->second];
        if (e.face1 >= 0) ok = false;
        else e.face1 = static_cast<std::int32_t>(f);
      }
      face_edges[f][k] = it->second;
    }
  }
  return ok;
}

ConvexPolyhedron makeConvexPolyhedron(std::vector<Eigen::Vector3d> vertices,
                                      const std::vector<std::vector<std::uint32_t>>& faces, const std::string& name) {
  ConvexPolyhedron c;
  c.name = name;
  c.vertices_m = std::move(vertices);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& v : c.vertices_m) centroid += v;
  centroid /= static_cast<double>(std::max<std::size_t>(1, c.vertices_m.size()));
  c.centroid_m = centroid;
  std::set<std::pair<std::uint32_t, std::uint32_t>> edge_set;
  c.face_vertex_offset.push_back(0);
  for (const auto& f : faces) {
    // Newell's method: robust normal of a planar polygon.
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < f.size(); ++k) {
      const Eigen::Vector3d& p = c.vertices_m[f[k]];
      const Eigen::Vector3d& q = c.vertices_m[f[(k + 1) % f.size()]];
      n += Eigen::Vector3d((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                           (p.x() - q.x()) * (p.y() + q.y()));
    }
    n.normalize();
    c.face_normals.push_back(n);
    c.face_offsets_m.push_back(n.dot(c.vertices_m[f[0]]));
    for (std::size_t k = 0; k < f.size(); ++k) {
      c.face_vertices.push_back(f[k]);
      std::uint32_t a = f[k], b = f[(k + 1) % f.size()];
      if (a > b) std::swap(a, b);
      edge_set.insert({a, b});
    }
    c.face_vertex_offset.push_back(static_cast<std::uint32_t>(c.face_vertices.size()));
  }
  for (const auto& e : edge_set) c.edges.push_back({e.first, e.second});
  double r2 = 0;
  for (const auto& v : c.vertices_m) r2 = std::max(r2, (v - centroid).squaredNorm());
  c.bounding_radius_m = std::sqrt(r2);
  return c;
}

namespace {
std::vector<Eigen::Vector3d> boxCorners(const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(c + Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  return v;
}
// Faces of the corner numbering above, counter-clockwise from outside.
const std::vector<std::vector<std::uint32_t>> kBoxFaces = {
    {0, 4, 6, 2}, {1, 3, 7, 5},   // -x, +x
    {0, 1, 5, 4}, {2, 6, 7, 3},   // -y, +y
    {0, 2, 3, 1}, {4, 5, 7, 6}};  // -z, +z
}  // namespace

ConvexPolyhedron makeBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half, const std::string& name) {
  return makeConvexPolyhedron(boxCorners(center, half), kBoxFaces, name);
}

TriangleMesh makeBoxMesh(const Eigen::Vector3d& center, const Eigen::Vector3d& half) {
  TriangleMesh m;
  m.vertices_m = boxCorners(center, half);
  for (const auto& f : kBoxFaces) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  m.buildConnectivity();
  return m;
}

}  // namespace icetank
