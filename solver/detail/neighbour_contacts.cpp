#include "solver/detail/neighbour_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace icetank::solver_detail {

namespace {

struct Pending {
  BodyHandle a, b;
  Eigen::Vector3d pa, pb, n;
  double depth;
  std::uint8_t kind;
};

void write(ContactBuffers& c, std::int64_t i, const Pending& p) {
  c.body_a(i) = p.a;
  c.body_b(i) = p.b;
  store3(c.point_a_m, i, p.pa);
  store3(c.point_b_m, i, p.pb);
  store3(c.normal, i, p.n);
  store3(c.tangent1, i, Eigen::Vector3d::Zero());   // the solver builds a basis from the normal
  store3(c.tangent2, i, Eigen::Vector3d::Zero());
  c.depth_m(i) = p.depth;
  c.impulse_limit_Ns(i) = kUnlimitedImpulse;
  c.patch_id(i) = -1;
  c.feature_id(i) = 0;
  c.pair_kind(i) = p.kind;
  c.position_correction(i) = 1;
  c.impulse_normal_Ns(i) = c.impulse_tangent1_Ns(i) = c.impulse_tangent2_Ns(i) = 0;
}

}  // namespace

void makeNeighbourContacts(const World& world, ContactBuffers& contacts, const NeighbourContactSettings& s) {
  const FloeBuffers& f = world.floes;
  const std::int64_t n = f.size();
  std::vector<Pending> out;
  if (n > 0) {
    double r_max = 0, x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (std::int64_t i = 0; i < n; ++i) {
      r_max = std::max(r_max, f.bounding_radius_m(i));
      x0 = std::min(x0, f.position_m(i, 0));
      y0 = std::min(y0, f.position_m(i, 1));
      x1 = std::max(x1, f.position_m(i, 0));
      y1 = std::max(y1, f.position_m(i, 1));
    }
    const double cell = std::max(2 * r_max, 1e-6);
    const auto nx = static_cast<std::int64_t>((x1 - x0) / cell) + 1, ny = static_cast<std::int64_t>((y1 - y0) / cell) + 1;
    auto cellOf = [&](std::int64_t i, std::int64_t& cx, std::int64_t& cy) {
      cx = std::min(nx - 1, static_cast<std::int64_t>((f.position_m(i, 0) - x0) / cell));
      cy = std::min(ny - 1, static_cast<std::int64_t>((f.position_m(i, 1) - y0) / cell));
    };
    // Counting sort of the floes by cell: count, scan, fill.
    std::vector<std::int64_t> start(static_cast<std::size_t>(nx * ny + 1), 0), sorted(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) {
      std::int64_t cx, cy;
      cellOf(i, cx, cy);
      ++start[static_cast<std::size_t>(cy * nx + cx + 1)];
    }
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    std::vector<std::int64_t> cursor(start.begin(), start.end() - 1);
    for (std::int64_t i = 0; i < n; ++i) {
      std::int64_t cx, cy;
      cellOf(i, cx, cy);
      sorted[static_cast<std::size_t>(cursor[static_cast<std::size_t>(cy * nx + cx)]++)] = i;
    }
    std::vector<std::int64_t> partners;
    for (std::int64_t i = 0; i < n; ++i) {
      std::int64_t cx, cy;
      cellOf(i, cx, cy);
      partners.clear();
      const Eigen::Vector3d ci = load3(f.position_m, i);
      for (std::int64_t yy = std::max<std::int64_t>(0, cy - 1); yy <= std::min(ny - 1, cy + 1); ++yy)
        for (std::int64_t xx = std::max<std::int64_t>(0, cx - 1); xx <= std::min(nx - 1, cx + 1); ++xx)
          for (std::int64_t k = start[static_cast<std::size_t>(yy * nx + xx)];
               k < start[static_cast<std::size_t>(yy * nx + xx + 1)]; ++k) {
            const std::int64_t j = sorted[static_cast<std::size_t>(k)];
            if (j <= i) continue;
            const Eigen::Vector3d d = load3(f.position_m, j) - ci;
            const double dist = std::hypot(d.x(), d.y());
            if (dist < f.bounding_radius_m(i) + f.bounding_radius_m(j) && dist > 1e-9) partners.push_back(j);
          }
      std::sort(partners.begin(), partners.end());
      for (std::int64_t j : partners) {
        const Eigen::Vector3d cj = load3(f.position_m, j);
        Eigen::Vector3d nrm(cj.x() - ci.x(), cj.y() - ci.y(), 0);
        const double dist = nrm.norm();
        nrm /= dist;
        const double ri = f.bounding_radius_m(i), rj = f.bounding_radius_m(j);
        const double depth = std::min(ri + rj - dist, s.max_depth_m);
        const Eigen::Vector3d mid = 0.5 * (ci + cj) + 0.5 * (ri - rj) * nrm;   // between the two surfaces
        out.push_back({floeHandle(i), floeHandle(j), mid + 0.5 * depth * nrm, mid - 0.5 * depth * nrm, nrm, depth,
                       static_cast<std::uint8_t>(s.floe_pair)});
      }
    }
  }
  if (world.vessel >= 0) {
    const RigidBody& v = world.bodies[static_cast<std::size_t>(world.vessel)];
    const BodyHandle vh = rigidHandle(static_cast<std::size_t>(world.vessel));
    const Eigen::Vector3d lo = v.aabb_min_m.array() - s.vessel_margin_m, hi = v.aabb_max_m.array() + s.vessel_margin_m;
    for (std::int64_t i = 0; i < n; ++i) {
      const Eigen::Vector3d c = load3(f.position_m, i);
      Eigen::Vector3d p(std::clamp(c.x(), lo.x(), hi.x()), std::clamp(c.y(), lo.y(), hi.y()), c.z());
      Eigen::Vector3d nrm = c - p;
      double dist = nrm.norm();
      const double r = f.bounding_radius_m(i);
      if (dist >= r) continue;
      double depth;
      if (dist > 1e-9) {
        nrm /= dist;
        depth = std::min(r - dist, s.max_depth_m);
      } else {
        // Centre inside the box (a floe the bow ran over): push out through the nearest side face.
        const double gaps[4] = {c.x() - lo.x(), hi.x() - c.x(), c.y() - lo.y(), hi.y() - c.y()};
        const int k = static_cast<int>(std::min_element(gaps, gaps + 4) - gaps);
        nrm = Eigen::Vector3d(k == 0 ? -1 : k == 1 ? 1 : 0, k == 2 ? -1 : k == 3 ? 1 : 0, 0);
        p = c - gaps[k] * nrm;
        depth = s.max_depth_m;
      }
      out.push_back({vh, floeHandle(i), p, p - depth * nrm, nrm, depth, static_cast<std::uint8_t>(s.vessel_pair)});
    }
  }
  contacts.resize(static_cast<std::int64_t>(out.size()));
  for (std::size_t k = 0; k < out.size(); ++k) write(contacts, static_cast<std::int64_t>(k), out[k]);
}

}  // namespace icetank::solver_detail
