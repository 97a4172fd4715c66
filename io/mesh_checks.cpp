// Closed-mesh checks (io/mesh_checks.hpp).
#include "io/mesh_checks.hpp"

#include "kernels/types/input_error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

namespace icetank {

namespace {

class Reporter {
 public:
  Reporter(const MeshNumbering& n, std::size_t max) : n_(n), max_(max) {}
  std::string v(std::uint32_t i) const {
    return std::to_string(n_.vertex_number && i < n_.vertex_number->size() ? (*n_.vertex_number)[i] : i + 1);
  }
  std::string f(std::size_t i) const {
    return std::to_string(n_.face_number && i < n_.face_number->size() ? (*n_.face_number)[i] : i + 1);
  }
  bool full() const { return defects.size() >= max_; }
  void add(MeshDefect::Kind kind, std::string element, std::string message) {
    if (!full()) defects.push_back({kind, std::move(element), std::move(message)});
  }
  std::vector<MeshDefect> defects;

 private:
  const MeshNumbering& n_;
  std::size_t max_;
};

struct EdgeUse {
  std::uint32_t lo, hi;   // vertex indices, lo < hi
  std::uint32_t face;
  bool forward;           // the face walks lo -> hi
  bool operator<(const EdgeUse& o) const {
    return std::tie(lo, hi, face, forward) < std::tie(o.lo, o.hi, o.face, o.forward);
  }
};

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

std::string formatVolume(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

std::vector<MeshDefect> findClosedMeshDefects(const TriangleMesh& mesh, const MeshNumbering& numbering,
                                              std::size_t max_defects) {
  using K = MeshDefect::Kind;
  Reporter r(numbering, max_defects);
  const auto nv = static_cast<std::uint32_t>(mesh.vertices_m.size());
  const auto& tris = mesh.triangles;
  for (std::uint32_t i = 0; i < nv; ++i)
    if (!mesh.vertices_m[i].allFinite())
      r.add(K::NonFiniteVertex, "vertex " + r.v(i), "coordinate is not finite; expected x y z in metres");
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (auto i : tris[f])
      if (i >= nv) {
        r.add(K::IndexOutOfRange, "face " + r.f(f), "names vertex index " + std::to_string(i) + " of " +
                                                        std::to_string(nv) + "; expected an existing vertex");
        break;
      }
  if (!r.defects.empty()) return r.defects;   // the geometric tests below would read out of range

  const auto corners = [&](std::size_t f) {
    return "(vertices " + r.v(tris[f][0]) + " " + r.v(tris[f][1]) + " " + r.v(tris[f][2]) + ")";
  };
  // Zero area: relative to the longest edge, so the test does not depend on the unit of length.
  std::vector<bool> repeated(tris.size(), false);
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const auto& t = tris[f];
    repeated[f] = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    const Eigen::Vector3d a = mesh.vertices_m[t[0]], b = mesh.vertices_m[t[1]], c = mesh.vertices_m[t[2]];
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (repeated[f] || !((b - a).cross(c - a).norm() > 1e-12 * longest))
      r.add(K::DegenerateTriangle, "face " + r.f(f),
            "triangle " + corners(f) + " has zero area; expected three distinct, non-collinear corners");
  }
  // The same vertex set twice, whatever the winding.
  std::map<std::array<std::uint32_t, 3>, std::size_t> first_face;
  for (std::size_t f = 0; f < tris.size(); ++f) {
    if (repeated[f]) continue;
    std::array<std::uint32_t, 3> key = tris[f];
    std::sort(key.begin(), key.end());
    const auto [it, inserted] = first_face.emplace(key, f);
    if (!inserted)
      r.add(K::DuplicateTriangle, "face " + r.f(f),
            "triangle " + corners(f) + " repeats face " + r.f(it->second) + "; expected every triangle once");
  }

  // Edge uses, sorted: each undirected edge must appear exactly twice, once in each direction.
  std::vector<EdgeUse> uses;
  uses.reserve(3 * tris.size());
  for (std::size_t f = 0; f < tris.size(); ++f) {
    if (repeated[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tris[f][k], b = tris[f][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(f), a < b});
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<std::uint32_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0u);
  bool edges_ok = true;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const std::string edge = "edge " + r.v(uses[i].lo) + "-" + r.v(uses[i].hi);
    std::string faces;
    for (std::size_t k = i; k < j; ++k) faces += (k > i ? ", " : "") + r.f(uses[k].face);
    const std::size_t count = j - i;
    if (count == 1) {
      edges_ok = false;
      r.add(K::OpenEdge, edge,
            "belongs to one face only (face " + faces +
                "): the mesh is open; expected every edge shared by exactly two faces (close the hole)");
    } else if (count > 2) {
      edges_ok = false;
      r.add(K::NonManifoldEdge, edge,
            "belongs to " + std::to_string(count) + " faces (" + faces +
                "): non-manifold; expected exactly two faces per edge");
    } else if (uses[i].forward == uses[i + 1].forward) {
      edges_ok = false;
      r.add(K::InconsistentOrientation, edge,
            "is walked in the same direction by faces " + faces +
                ": inconsistent orientation; expected neighbouring faces wound the same way (flip face " +
                r.f(uses[i + 1].face) + ")");
    }
    parent[findRoot(parent, uses[i].lo)] = findRoot(parent, uses[i].hi);
    i = j;
  }
  if (!edges_ok || r.full()) return r.defects;

  // Outward: the signed volume of each connected part (Sec. 4.1 step 1, apex at the mean vertex) is > 0.
  Eigen::Vector3d apex = Eigen::Vector3d::Zero(), lo = mesh.vertices_m.empty() ? apex : mesh.vertices_m[0], hi = lo;
  for (const auto& p : mesh.vertices_m) apex += p, lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (nv > 0) apex /= nv;
  std::map<std::uint32_t, std::pair<double, std::size_t>> part_volume;   // root -> (volume, first face)
  for (std::size_t f = 0; f < tris.size(); ++f) {
    if (repeated[f]) continue;
    const Eigen::Vector3d a = mesh.vertices_m[tris[f][0]] - apex, b = mesh.vertices_m[tris[f][1]] - apex,
                          c = mesh.vertices_m[tris[f][2]] - apex;
    auto& pv = part_volume.emplace(findRoot(parent, tris[f][0]), std::make_pair(0.0, f)).first->second;
    pv.first += a.dot(b.cross(c)) / 6.0;
  }
  const double extent = (hi - lo).norm();
  for (const auto& [root, pv] : part_volume) {
    if (std::abs(pv.first) <= 1e-12 * extent * extent * extent) {
      r.add(K::ZeroVolume, "face " + r.f(pv.second),
            "the closed part containing this face encloses no volume; expected a solid hull");
    } else if (pv.first < 0) {
      r.add(K::InwardOrientation, "face " + r.f(pv.second),
            "the closed part containing this face has negative volume (" + formatVolume(pv.first) +
                " m^3): its faces are wound inward; expected counter-clockwise seen from outside (reverse them)");
    }
  }
  return r.defects;
}

void requireClosedMesh(const TriangleMesh& mesh, const std::string& file, const MeshNumbering& numbering) {
  const auto defects = findClosedMeshDefects(mesh, numbering, 1);
  if (!defects.empty()) throw InputError(file, defects[0].element, defects[0].message);
}

}  // namespace icetank
