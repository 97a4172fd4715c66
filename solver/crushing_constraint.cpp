#include "solver/crushing_constraint.hpp"

#include "kernels/geometry/polygon.hpp"
#include "kernels/parallel.hpp"
#include "kernels/random.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace icetank {

namespace {

constexpr double kCoincide_m = 1e-8;        // Sec. 5.2.1: both ends of an edge this close to a section edge
constexpr double kNormalZFloor = 0.05;      // Sec. 5.2.2: cut-off of n_z N_contacts (paper model only)
constexpr double kMinPatchArea_m2 = 1e-14;  // below this the overlap is a touching edge, not a patch
constexpr double kTouch_m = 5e-9;           // growth of the ice pieces for a contact that only touches; below
                                            // kCoincide_m, so the sliver's edges still coincide with the hull's
// Sec. 5.2.1 discards a patch whose normal points from the hull into the ice (negative z). A vertical wall
// gives n_z = 0 up to rounding, which must stay valid (it is the 0.05 cut-off case), hence the tolerance.
constexpr double kNormalZInvalid = -1e-9;

// Alg. 5: distance from point r to the edge r1-r2 in 2D.
double pointEdgeDistance(const Eigen::Vector2d& r, const Eigen::Vector2d& r1, const Eigen::Vector2d& r2) {
  const Eigen::Vector2d e = r2 - r1;
  const double len = e.norm();
  if (len < 1e-12) return (r - r1).norm();   // Alg. 10's guard for a degenerate edge
  const Eigen::Vector2d d = e / len;
  const double t = d.dot(r - r1);
  if (t < 0) return (r - r1).norm();
  if (t > len) return (r - r2).norm();
  return std::abs(Eigen::Vector2d(-d.y(), d.x()).dot(r - r1));
}

// One Sutherland–Hodgman pass: keeps the part of `in` on the left of the directed line a->b (inside of a
// counter-clockwise convex polygon). Works for any subject loop, so the winding number, and with it the
// signed area, of the result is exactly that of the subject restricted to the half-plane.
void clipHalfPlane(const std::vector<Eigen::Vector2d>& in, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   std::vector<Eigen::Vector2d>& out) {
  out.clear();
  const std::size_t n = in.size();
  if (n == 0) return;
  const Eigen::Vector2d e = b - a;
  auto side = [&](const Eigen::Vector2d& p) { return e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()); };
  Eigen::Vector2d prev = in[n - 1];
  double s_prev = side(prev);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& cur = in[i];
    const double s_cur = side(cur);
    if (s_cur >= 0) {
      if (s_prev < 0) out.push_back(prev + (s_prev / (s_prev - s_cur)) * (cur - prev));
      out.push_back(cur);
    } else if (s_prev >= 0) {
      out.push_back(prev + (s_prev / (s_prev - s_cur)) * (cur - prev));
    }
    prev = cur;
    s_prev = s_cur;
  }
}

// Sec. 5.2.1 normal accumulation: every edge of the clipped part whose two ends lie within 1e-8 m of one
// section edge (Alg. 5) adds that section edge's hull normal. Weighted by the edge's length, where the paper
// adds unit normals: a hull face cut into many small triangles then counts as much as one large triangle, so
// the patch normal does not depend on the tessellation. Consecutive part edges follow consecutive section
// edges, so the search starts where the last one matched.
Eigen::Vector3d accumulateHullNormal(const std::vector<Eigen::Vector2d>& part, const HullSection& S,
                                     std::uint32_t b, std::uint32_t n) {
  Eigen::Vector3d n_ice = Eigen::Vector3d::Zero();
  std::uint32_t hint = 0;
  for (std::size_t e = 0; e < part.size(); ++e) {
    const Eigen::Vector2d& r1 = part[e];
    const Eigen::Vector2d& r2 = part[(e + 1) % part.size()];
    for (std::uint32_t t = 0; t < n; ++t) {
      const std::uint32_t s = (hint + t) % n;
      const Eigen::Vector2d& s1 = S.points_m[b + s];
      const Eigen::Vector2d& s2 = S.points_m[b + (s + 1) % n];
      if (pointEdgeDistance(r1, s1, s2) < kCoincide_m && pointEdgeDistance(r2, s1, s2) < kCoincide_m) {
        n_ice += (r2 - r1).norm() * S.normals[b + s];
        hint = s;
        break;
      }
    }
  }
  return n_ice;
}

}  // namespace

// Named, not file-local: CrushingConstraint::Group holds these, and a class with members of a file-local type
// is flagged (-Wsubobject-linkage) once the unity build includes this file into a batch.
namespace crushing_detail {

// A clipped part: its points in a flat buffer, its area terms and the patch (lowest part index) it joins.
struct Part {
  std::uint32_t begin = 0, count = 0, group = 0;
  double area_m2 = 0;
  Eigen::Vector2d moment_m3 = Eigen::Vector2d::Zero();   // area * centroid
  Eigen::Vector3d n_ice = Eigen::Vector3d::Zero();
};

struct Aabb2 {
  Eigen::Vector2d lo{1e300, 1e300}, hi{-1e300, -1e300};
  void add(const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool overlaps(const Aabb2& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
};

}  // namespace crushing_detail

namespace {

using crushing_detail::Aabb2;
using crushing_detail::Part;

// True when two parts share a piece of boundary of positive length (adjacent convex pieces of one ice body:
// the parts meet along the pieces' common edge, running it in opposite directions).
bool partsTouch(const std::vector<Eigen::Vector2d>& pts, const Part& A, const Part& B) {
  for (std::uint32_t i = 0; i < A.count; ++i) {
    const Eigen::Vector2d& a0 = pts[A.begin + i];
    const Eigen::Vector2d& a1 = pts[A.begin + (i + 1) % A.count];
    const Eigen::Vector2d d = a1 - a0;
    const double len = d.norm();
    if (len < kCoincide_m) continue;
    const Eigen::Vector2d u = d / len;
    for (std::uint32_t j = 0; j < B.count; ++j) {
      const Eigen::Vector2d& b0 = pts[B.begin + j];
      const Eigen::Vector2d& b1 = pts[B.begin + (j + 1) % B.count];
      const Eigen::Vector2d w0 = b0 - a0, w1 = b1 - a0;
      if (std::abs(u.x() * w0.y() - u.y() * w0.x()) > kCoincide_m) continue;   // b0 off the line of a
      if (std::abs(u.x() * w1.y() - u.y() * w1.x()) > kCoincide_m) continue;   // b1 off the line of a
      const double t0 = u.dot(w0), t1 = u.dot(w1);
      const double overlap = std::min(len, std::max(t0, t1)) - std::max(0.0, std::min(t0, t1));
      if (overlap > kCoincide_m) return true;
    }
  }
  return false;
}

}  // namespace

double paperCrushingImpulseLimit_Ns(double dt_s, double gamma, double sigma_c_Pa, double area_m2, double normal_z,
                                    std::int32_t contact_count) {
  return dt_s * gamma * sigma_c_Pa * area_m2 /
         std::max(kNormalZFloor, normal_z * static_cast<double>(contact_count));
}

double crushingContactArea_m2(double polygon_area_m2, double normal_z, double width_m, double thickness_m) {
  // A plane face through the ice edge, seen in the vertical section across the waterline: while the face has
  // not cut through the thickness, the crushed region is a triangle whose side on the face is 1 / n_z times
  // its top side (the plan-view penetration), so the face area in contact is A_polygon / n_z; once the face
  // reaches the ice's bottom (plan-view penetration > h n_z / n_h) the contact is the full-thickness strip of
  // slant height h / n_h along the width w. The smaller of the two is the one that applies (they are equal at
  // the transition). n_z is clamped to [0, 1]: rounding leaves a vertical wall's n_z a little below zero.
  const double nz = std::clamp(normal_z, 0.0, 1.0);
  const double nh = std::sqrt(std::max(0.0, 1.0 - nz * nz));
  const double inf = std::numeric_limits<double>::infinity();
  const double shallow_m2 = nz > 0 ? polygon_area_m2 / nz : inf;
  const double strip_m2 = nh > 0 ? width_m * thickness_m / nh : inf;
  return std::min(shallow_m2, strip_m2);
}

double contactCrushingImpulseLimit_Ns(double dt_s, double gamma, double sigma_c_Pa, double contact_area_m2,
                                      std::int32_t contact_count) {
  return dt_s * gamma * sigma_c_Pa * contact_area_m2 / static_cast<double>(std::max<std::int32_t>(1, contact_count));
}

bool isBreakableFloe(std::uint32_t flags, double area_m2, double thickness_m, double breakable_length_ratio) {
  return (flags & kFloeBreakable) != 0 && area_m2 > breakable_length_ratio * thickness_m * thickness_m;
}

bool crushesAgainstHull(std::uint32_t flags, double area_m2, double thickness_m, const IceProperties& ice) {
  if (ice.breakable) return isBreakableFloe(flags, area_m2, thickness_m, ice.breakable_length_ratio);
  return area_m2 > ice.breakable_length_ratio * thickness_m * thickness_m;
}

std::uint64_t crushingGammaKey(BodyHandle ice, const World& world) {
  if (!isRigid(ice)) return world.floes.id(static_cast<std::int64_t>(ice));
  return (std::uint64_t(1) << 63) | handleIndex(ice);   // floe ids never reach the top bit
}

// One ice body touching the vessel: its contacts (a range of pairs_) and everything computed for it.
struct CrushingConstraint::Group {
  BodyHandle ice = 0;
  std::int64_t floe = -1;
  std::int32_t level_ice = -1;
  bool limit_only = false;   // a floe below the breakable size: crushing limit, but push-out and no fracture
  BodyHandle vessel = 0;
  std::size_t pair_begin = 0, pair_end = 0;
  double sigma_c_Pa = 0;
  double thickness_m = 0;
  std::vector<CrushingPatch> patches;
  std::vector<std::int32_t> contact_patch;   // per contact of the group: local patch, -1 for none
  // Work space, reused.
  SlicePlane plane;
  HullSection section;
  SliceScratch scratch;
  std::vector<std::vector<Eigen::Vector2d>> pieces;   // convex pieces of the ice, in-plane coordinates
  std::vector<Aabb2> piece_boxes;
  std::vector<Eigen::Vector2d> loop, clip_a, clip_b;
  std::vector<Eigen::Vector2d> patch_2d;             // per patch: in-plane load point
  std::vector<Part> parts;                            // clipped parts of the current section loop
  std::vector<Eigen::Vector2d> part_points;
};

CrushingConstraint::CrushingConstraint(const RigidBody& vessel)
    : slicer_(vessel.fluid_mesh ? vessel.fluid_mesh
                                : throw std::invalid_argument("CrushingConstraint: vessel '" + vessel.name +
                                                              "' has no fluid mesh to slice")) {}

CrushingConstraint::~CrushingConstraint() = default;

void CrushingConstraint::apply(const World& world, ContactBuffers& contacts, CrushingPatches& out,
                               const IceProperties& ice, double dt_s, std::uint64_t seed, std::int64_t step) {
  out.clear();
  if (world.vessel < 0) return;
  const BodyHandle vessel = rigidHandle(static_cast<std::size_t>(world.vessel));

  // 1. The vessel's contacts with ice, grouped by ice body (sorted: deterministic order). Every floe gets
  // its crushing limit: ice transmits at most sigma_c over the contact area, whatever its size. A floe below
  // the L_breakable size (crushesAgainstHull false) is "limit only": it keeps the split-impulse push-out and
  // no fracture reads its patches (fracture/fracture_batch.cpp skips floes not flagged breakable). Without
  // its limit a piece trapped between the towed hull and the static level sheet has no finite impulse that
  // satisfies both contacts: the contact problem is infeasible and no solver converges (docs/crushing.md).
  pairs_.clear();
  for (std::int64_t c = 0; c < contacts.size(); ++c) {
    if (contacts.pair_kind(c) != static_cast<std::uint8_t>(ContactPair::IceStructure)) continue;
    const BodyHandle a = contacts.body_a(c), b = contacts.body_b(c);
    if (a != vessel && b != vessel) continue;
    const BodyHandle other = a == vessel ? b : a;
    if (!isRigid(other)) {
      const std::int64_t i = other;
      if (i >= world.floes.size()) continue;
    } else {
      bool is_sheet = false;
      for (const LevelIce& l : world.level_ice) is_sheet |= l.body == handleIndex(other);
      if (!is_sheet) continue;
    }
    pairs_.emplace_back(other, c);
  }
  std::sort(pairs_.begin(), pairs_.end());
  std::size_t n_groups = 0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) n_groups += (k == 0 || pairs_[k].first != pairs_[k - 1].first);
  if (groups_.size() < n_groups) groups_.resize(n_groups);
  for (std::size_t k = 0, g = 0; k < pairs_.size(); ++g) {
    Group& G = groups_[g];
    G.ice = pairs_[k].first;
    G.pair_begin = k;
    while (k < pairs_.size() && pairs_[k].first == G.ice) ++k;
    G.pair_end = k;
    G.floe = -1;
    G.level_ice = -1;
    G.limit_only = false;
    G.vessel = vessel;
    if (isRigid(G.ice)) {
      for (std::size_t l = 0; l < world.level_ice.size(); ++l)
        if (world.level_ice[l].body == handleIndex(G.ice)) G.level_ice = static_cast<std::int32_t>(l);
    } else {
      G.floe = static_cast<std::int64_t>(G.ice);
      G.limit_only = !crushesAgainstHull(world.floes.flags(G.floe), world.floes.area_m2(G.floe),
                                         world.floes.thickness_m(G.floe), ice);
    }
  }

  // 2. Patches and associations per group, in parallel; each group writes only its own slot.
  Group* groups = groups_.data();
  const ContactBuffers& cref = contacts;
  const CrushingAreaModel model = ice.crushing_area_model;
  parallelFor("icetank::crushing::patches", static_cast<Index>(n_groups),
              [&](Index g) { computeGroup(world, cref, groups[g], dt_s, seed, step, model); });

  // 3. Ordered collection.
  std::vector<std::int32_t> base(n_groups + 1, 0);
  for (std::size_t g = 0; g < n_groups; ++g)
    base[g + 1] = base[g] + static_cast<std::int32_t>(groups_[g].patches.size());
  out.patches.reserve(static_cast<std::size_t>(base[n_groups]));
  for (std::size_t g = 0; g < n_groups; ++g)
    out.patches.insert(out.patches.end(), groups_[g].patches.begin(), groups_[g].patches.end());

  // 4. Limits and patch ids into the contacts (every contact belongs to exactly one group).
  const auto limit = contacts.impulse_limit_Ns;
  const auto patch_id = contacts.patch_id;
  const auto correction = contacts.position_correction;
  const auto* pairs = pairs_.data();
  const CrushingPatch* patches = out.patches.data();
  const std::int32_t* bases = base.data();
  parallelFor("icetank::crushing::limits", static_cast<Index>(n_groups), [&](Index g) {
    const Group& G = groups[g];
    for (std::size_t k = G.pair_begin; k < G.pair_end; ++k) {
      const std::int64_t c = pairs[k].second;
      const std::int32_t local = G.contact_patch[k - G.pair_begin];
      if (local >= 0) {
        const std::int32_t id = bases[g] + local;
        limit(c) = patches[id].impulse_limit_Ns;
        patch_id(c) = id;
      } else {
        limit(c) = kUnlimitedImpulse;   // touching, but no valid patch (Sec. 5.2.1 validity rules)
        patch_id(c) = -1;
      }
      if (!G.limit_only) correction(c) = 0;   // breakable ice against the vessel: no push-out (Sec. 5.6)
    }
  });
}

void CrushingConstraint::addEdgePatch(const ContactBuffers& contacts, Group& G) const {
  const BodyHandle vessel_handle = G.vessel;
  Eigen::Vector3d n_sum = Eigen::Vector3d::Zero(), point_sum = Eigen::Vector3d::Zero();
  for (std::size_t k = G.pair_begin; k < G.pair_end; ++k) {
    const std::int64_t c = pairs_[k].second;
    // The patch normal points from the ice into the vessel; contact normals point from a to b.
    const double sign = contacts.body_b(c) == vessel_handle ? 1.0 : -1.0;
    n_sum += sign * load3(contacts.normal, c);
    point_sum += 0.5 * (load3(contacts.point_a_m, c) + load3(contacts.point_b_m, c));
  }
  if (!(n_sum.norm() > 0)) return;
  const double h = G.thickness_m;
  const Eigen::Vector3d point_m = point_sum / static_cast<double>(G.pair_end - G.pair_begin);
  CrushingPatch patch;
  patch.ice = G.ice;
  patch.floe_index = G.floe;
  patch.may_fracture = false;
  patch.area_m2 = h * h;
  patch.width_m = h;
  patch.normal = n_sum.normalized();
  patch.load_point_m = point_m;
  const Eigen::Vector2d c2 = G.plane.toPlane(point_m);
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(0.5, -0.5), Eigen::Vector2d(0.5, 0.5),
                                        Eigen::Vector2d(-0.5, 0.5)})
    patch.polygon_m.push_back(G.plane.toWorld(c2 + h * corner).head<2>());
  G.patches.push_back(std::move(patch));
  G.patch_2d.push_back(c2);
  G.limit_only = true;   // keeps the split-impulse push-out (step 4 of apply)
}

void CrushingConstraint::computeGroup(const World& world, const ContactBuffers& contacts, Group& G, double dt_s,
                                      std::uint64_t seed, std::int64_t step, CrushingAreaModel model) const {
  const RigidBody& vessel = world.bodies[static_cast<std::size_t>(world.vessel)];
  G.patches.clear();
  G.patch_2d.clear();
  G.contact_patch.assign(G.pair_end - G.pair_begin, -1);

  // The ice's top-face plane and its convex pieces in in-plane coordinates (Sec. 5.2.1: everything in the
  // frame of the top face).
  SliceFootprint footprint;
  std::size_t n_pieces = 0;
  auto piece = [&](std::size_t k) -> std::vector<Eigen::Vector2d>& {
    if (G.pieces.size() <= k) G.pieces.resize(k + 1);
    G.pieces[k].clear();
    return G.pieces[k];
  };
  if (G.floe >= 0) {
    const FloeBuffers& f = world.floes;
    const std::int64_t i = G.floe;
    const Eigen::Quaterniond q = loadQuat(f.orientation, i);
    const Eigen::Vector3d top = load3(f.position_m, i) + q * Eigen::Vector3d(0, 0, 0.5 * f.thickness_m(i));
    G.plane = SlicePlane::fromFrame(top, q);
    G.sigma_c_Pa = f.sigma_c_Pa(i);
    G.thickness_m = f.thickness_m(i);
    footprint.center_m = Eigen::Vector2d::Zero();
    footprint.radius_m = f.bounding_radius_m(i);
    if (f.piece_offset(i + 1) == f.piece_offset(i)) {   // convex: the outline is the one piece
      auto& p = piece(n_pieces++);
      for (std::uint32_t k = f.vertex_offset(i); k < f.vertex_offset(i + 1); ++k) p.push_back(load2(f.vertices_m, k));
    } else {
      for (std::uint32_t pc = f.piece_offset(i); pc < f.piece_offset(i + 1); ++pc) {
        auto& p = piece(n_pieces++);
        for (std::uint32_t k = f.piece_vertex_offset(pc); k < f.piece_vertex_offset(pc + 1); ++k)
          p.push_back(load2(f.piece_vertices_m, k));
      }
    }
  } else if (G.level_ice >= 0) {
    const LevelIce& l = world.level_ice[static_cast<std::size_t>(G.level_ice)];
    G.plane = SlicePlane::horizontal(l.top_z_m);
    G.sigma_c_Pa = l.sigma_c_Pa;
    G.thickness_m = l.thickness_m;
    footprint = slicer_.wholeHullFootprint(vessel.position_m, vessel.orientation, G.plane);
    if (l.convex_pieces_m.empty()) {
      piece(n_pieces++) = l.outline_m;
    } else {
      for (const Polygon2& pc : l.convex_pieces_m) piece(n_pieces++) = pc;
    }
  } else {
    return;
  }
  if (G.piece_boxes.size() < n_pieces) G.piece_boxes.resize(n_pieces);
  for (std::size_t k = 0; k < n_pieces; ++k) {
    if (signedArea(G.pieces[k]) < 0) std::reverse(G.pieces[k].begin(), G.pieces[k].end());
    G.piece_boxes[k] = Aabb2{};
    for (const auto& p : G.pieces[k]) G.piece_boxes[k].add(p);
  }

  slicer_.slice(vessel, G.plane, footprint, G.section, G.scratch);
  const HullSection& S = G.section;

  // Section ∩ ice: clip every loop against every convex piece (grown outwards by grow_m); the parts of one
  // loop that touch along a piece boundary are one patch (what a boolean intersection with the whole outline
  // gives), parts that do not touch are separate patches. Returns whether any part had an area.
  auto buildPatches = [&](double grow_m) {
    bool any_part = false;
    for (std::size_t L = 0; L < S.loopCount(); ++L) {
      const std::uint32_t b = S.loop_offset[L], n = S.loopSize(L);
      Aabb2 box;
      for (std::uint32_t k = b; k < b + n; ++k) box.add(S.points_m[k]);
      box.lo.array() -= grow_m;
      box.hi.array() += grow_m;
      G.parts.clear();
      G.part_points.clear();
      for (std::size_t pc = 0; pc < n_pieces; ++pc) {
        if (!box.overlaps(G.piece_boxes[pc])) continue;
        const auto& P = G.pieces[pc];
        G.clip_a.assign(S.points_m.begin() + b, S.points_m.begin() + b + n);
        for (std::size_t e = 0; e < P.size() && !G.clip_a.empty(); ++e) {
          Eigen::Vector2d p0 = P[e], p1 = P[(e + 1) % P.size()];
          if (grow_m > 0) {   // the edge's line moved outwards (to the right of a counter-clockwise edge)
            const Eigen::Vector2d d = (p1 - p0).normalized();
            const Eigen::Vector2d out(d.y(), -d.x());
            p0 += grow_m * out;
            p1 += grow_m * out;
          }
          clipHalfPlane(G.clip_a, p0, p1, G.clip_b);
          std::swap(G.clip_a, G.clip_b);
        }
        const auto& part = G.clip_a;
        if (part.size() < 3) continue;
        const double a = signedArea(part);
        if (!(a > kMinPatchArea_m2)) continue;
        any_part = true;
        Part pt;
        pt.begin = static_cast<std::uint32_t>(G.part_points.size());
        pt.count = static_cast<std::uint32_t>(part.size());
        pt.area_m2 = a;
        pt.moment_m3 = a * centroid(part);
        pt.n_ice = accumulateHullNormal(part, S, b, n);
        pt.group = static_cast<std::uint32_t>(G.parts.size());
        G.part_points.insert(G.part_points.end(), part.begin(), part.end());
        G.parts.push_back(pt);
      }
      // Connected parts: union by shared boundary, every part labelled with its lowest connected part.
      for (std::size_t i = 0; i < G.parts.size(); ++i)
        for (std::size_t j = i + 1; j < G.parts.size(); ++j)
          if (G.parts[j].group != G.parts[i].group && partsTouch(G.part_points, G.parts[i], G.parts[j])) {
            const std::uint32_t from = G.parts[j].group, to = G.parts[i].group;
            for (Part& q : G.parts)
              if (q.group == from) q.group = to;
          }
      for (std::size_t r = 0; r < G.parts.size(); ++r) {
        if (G.parts[r].group != r) continue;   // not the first part of its patch
        double area = 0;
        Eigen::Vector2d moment = Eigen::Vector2d::Zero();
        Eigen::Vector3d n_ice = Eigen::Vector3d::Zero();
        const Part* largest = nullptr;
        for (const Part& q : G.parts) {
          if (q.group != r) continue;
          area += q.area_m2;
          moment += q.moment_m3;
          n_ice += q.n_ice;
          if (largest == nullptr || q.area_m2 > largest->area_m2) largest = &q;
        }
        const double n_len = n_ice.norm();
        if (!(n_len > 0)) continue;                                 // no hull edge in the overlap: invalid
        const Eigen::Vector3d normal = -n_ice / n_len;               // from the ice into the vessel
        if (normal.dot(G.plane.n) < kNormalZInvalid) continue;       // pointing from the hull into the ice
        // Width w along the waterline: the patch's extent (all parts) along the in-plane tangent of its normal.
        // A face whose normal lies along the plane normal (a flat bottom) has no waterline direction; w does not
        // matter there (crushingContactArea_m2 uses A_polygon).
        double width = 0;
        const Eigen::Vector2d n_in(normal.dot(G.plane.u), normal.dot(G.plane.v));
        if (n_in.norm() > 1e-12) {
          const Eigen::Vector2d t(-n_in.y() / n_in.norm(), n_in.x() / n_in.norm());
          double lo = std::numeric_limits<double>::infinity(), hi = -lo;
          for (const Part& q : G.parts) {
            if (q.group != r) continue;
            for (std::uint32_t k = q.begin; k < q.begin + q.count; ++k) {
              const double s = t.dot(G.part_points[k]);
              lo = std::min(lo, s);
              hi = std::max(hi, s);
            }
          }
          width = hi - lo;
        }
        CrushingPatch patch;
        patch.width_m = width;
        // A patch of several parts reports its largest part as its polygon (area, load point and normal are
        // those of the whole patch).
        for (std::uint32_t k = largest->begin; k < largest->begin + largest->count; ++k)
          patch.polygon_m.push_back(G.plane.toWorld(G.part_points[k]).head<2>());
        const Eigen::Vector2d c2 = moment / area;
        patch.ice = G.ice;
        patch.floe_index = G.floe;
        patch.level_ice = G.level_ice;
        patch.may_fracture = !G.limit_only;
        patch.area_m2 = area;
        patch.normal = normal;
        patch.load_point_m = G.plane.toWorld(c2);
        G.patches.push_back(std::move(patch));
        G.patch_2d.push_back(c2);
      }
    }
    return any_part;
  };
  // A contact whose ice only touches the hull (the narrow phase keeps overlaps down to -1e-10 m; the bow
  // may reach the ice edge exactly) has no overlap of any area, so no patch, and it would stay unlimited:
  // a rigid, unbounded load at the step of first contact. Then the pieces are grown by kTouch_m and clipped
  // again: the sliver is the zero-penetration patch, with the hull's normal and the contact's width, so a
  // vertical wall gets the full-thickness strip w h at once and a sloping face about zero (a line contact).
  if (!buildPatches(0.0)) buildPatches(kTouch_m);
  // A floe whose top-face plane gives no overlap at all touches the hull with an edge or a corner below that
  // plane (tilted pieces turned by the bow, pieces jammed between the hull's side and the level ice). Without
  // a limit such a piece is rigid between the hull and the static sheet and its contact problem has no finite
  // solution (docs/solver.md, convergence study). It still crushes at sigma_c: the edge patch spreads the
  // contacts over a square of the ice thickness, the area over which an ice edge bears on a face
  // (docs/crushing.md, "Edge contacts"). Limit only: no section geometry, so nothing for fracture to read.
  if (G.patches.empty() && G.floe >= 0) addEdgePatch(contacts, G);
  if (G.patches.empty()) return;

  // Sec. 5.2.2: each contact (mid-point of its witness points, in the top-face frame) goes to the patch with
  // the nearest vertical load point; ties go to the lower patch.
  for (std::size_t k = G.pair_begin; k < G.pair_end; ++k) {
    const std::int64_t c = pairs_[k].second;
    const Eigen::Vector3d mid = 0.5 * (load3(contacts.point_a_m, c) + load3(contacts.point_b_m, c));
    const Eigen::Vector2d r = G.plane.toPlane(mid);
    std::int32_t best = 0;
    double best_d = (r - G.patch_2d[0]).squaredNorm();
    for (std::size_t p = 1; p < G.patches.size(); ++p) {
      const double d = (r - G.patch_2d[p]).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = static_cast<std::int32_t>(p);
      }
    }
    G.contact_patch[k - G.pair_begin] = best;
    ++G.patches[static_cast<std::size_t>(best)].contact_count;
  }
  CounterRng rng(seed, RandomStream::CrushingGamma, static_cast<std::uint64_t>(step), crushingGammaKey(G.ice, world));
  for (CrushingPatch& p : G.patches) {
    p.gamma = rng.uniform(0.5, 1.0);
    const double nz = p.normal.dot(G.plane.n);
    const double n_count = static_cast<double>(std::max<std::int32_t>(1, p.contact_count));
    if (model == CrushingAreaModel::Paper) {
      p.impulse_limit_Ns = paperCrushingImpulseLimit_Ns(dt_s, p.gamma, G.sigma_c_Pa, p.area_m2, nz, p.contact_count);
      p.contact_area_m2 = n_count * p.area_m2 / std::max(kNormalZFloor, nz * static_cast<double>(p.contact_count));
    } else {
      p.contact_area_m2 = crushingContactArea_m2(p.area_m2, nz, p.width_m, G.thickness_m);
      p.impulse_limit_Ns = contactCrushingImpulseLimit_Ns(dt_s, p.gamma, G.sigma_c_Pa, p.contact_area_m2,
                                                          p.contact_count);
    }
  }
}

void accumulatePatchForces(const ContactBuffers& contacts, double dt_s, CrushingPatches& patches) {
  for (CrushingPatch& p : patches.patches) p.force_N.setZero();
  const std::int64_t n_patches = static_cast<std::int64_t>(patches.patches.size());
  // Serial, in contact order: a fixed summation order, and the vessel's contacts are few.
  for (std::int64_t c = 0; c < contacts.size(); ++c) {
    const std::int32_t id = contacts.patch_id(c);
    if (id < 0 || id >= n_patches) continue;
    CrushingPatch& p = patches.patches[static_cast<std::size_t>(id)];
    // Impulse on body b (the normal points from a to b); the ice gets it if it is b, its opposite if it is a.
    const Eigen::Vector3d J = load3(contacts.normal, c) * contacts.impulse_normal_Ns(c) +
                              load3(contacts.tangent1, c) * contacts.impulse_tangent1_Ns(c) +
                              load3(contacts.tangent2, c) * contacts.impulse_tangent2_Ns(c);
    const double sign = contacts.body_b(c) == p.ice ? 1.0 : -1.0;
    p.force_N += sign * J / dt_s;
  }
}

}  // namespace icetank
