#include "solver/hull_load_split.hpp"

#include "kernels/buffer.hpp"
#include "kernels/parallel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace icetank {

HullRegions HullRegions::fromWaterline(const HullSlicer& slicer, const RigidBody& vessel, double waterline_z_m) {
  const SlicePlane plane = SlicePlane::horizontal(waterline_z_m);
  HullSection section;
  SliceScratch scratch;
  slicer.sliceBruteForce(vessel.position_m, vessel.orientation, plane, section, scratch);
  HullRegions r;
  if (section.points_m.empty()) return r;   // the hull does not cut the water line: every load is "side"
  const Eigen::Quaterniond to_body = vessel.orientation.conjugate();
  double half_breadth_m = 0;
  double stem_x_m = -std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector3d> body_points;
  body_points.reserve(section.points_m.size());
  for (const Eigen::Vector2d& p : section.points_m) {
    const Eigen::Vector3d b = to_body * (plane.toWorld(p) - vessel.position_m);
    body_points.push_back(b);
    half_breadth_m = std::max(half_breadth_m, std::abs(b.y()));
    stem_x_m = std::max(stem_x_m, b.x());
  }
  double shoulder_x_m = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& b : body_points)
    if (std::abs(b.y()) >= 0.97 * half_breadth_m) shoulder_x_m = std::max(shoulder_x_m, b.x());
  r.stem_x_m = stem_x_m;
  r.shoulder_x_m = shoulder_x_m;
  r.bow_x_m = 0.5 * (stem_x_m + shoulder_x_m);
  return r;
}

namespace {
enum LoadPart { kSheet = 0, kPieces, kSubmerged, kLimited, kBow, kShoulder, kSide, kBottom, kParts };
using Parts = std::array<Eigen::Vector3d, kParts>;
ICETANK_KERNEL Parts zeroParts() {
  Parts p;
  for (Eigen::Vector3d& v : p) v.setZero();
  return p;
}
}  // namespace

HullLoadSplit splitHullLoad(const World& world, const ContactBuffers& contacts, const HullRegions& regions,
                            double dt_s) {
  HullLoadSplit out;
  if (world.vessel < 0) return out;
  const RigidBody& vessel = world.bodies[static_cast<std::size_t>(world.vessel)];
  const BodyHandle vh = rigidHandle(static_cast<std::size_t>(world.vessel));
  const Eigen::Vector3d com_m = vessel.position_m;
  const Eigen::Quaterniond to_body = vessel.orientation.conjugate();
  // Per rigid body: 1 for a level-ice sheet, so that the body reads a View, not World::bodies (host structs).
  const auto n_bodies = static_cast<std::int64_t>(world.bodies.size());
  const Buffer<std::uint8_t> is_sheet(
      Kokkos::view_alloc("icetank::hull_load_split::is_sheet", Kokkos::WithoutInitializing), n_bodies);
  for (std::int64_t j = 0; j < n_bodies; ++j)
    is_sheet(j) = world.bodies[static_cast<std::size_t>(j)].role == BodyRole::LevelIce ? 1 : 0;
  const auto ba = contacts.body_a, bb = contacts.body_b;
  const auto pa = contacts.point_a_m, pb = contacts.point_b_m;
  const auto n = contacts.normal, t1 = contacts.tangent1, t2 = contacts.tangent2;
  const auto pn = contacts.impulse_normal_Ns, p1 = contacts.impulse_tangent1_Ns, p2 = contacts.impulse_tangent2_Ns;
  const auto limit = contacts.impulse_limit_Ns;
  const auto thickness = world.floes.thickness_m;
  const Parts sum = parallelReduceOrdered<Parts>(
      "icetank::solver::hull_load_split", contacts.size(), zeroParts(),
      [=](Index b, Index e) {
        Parts s = zeroParts();
        for (Index i = b; i < e; ++i) {
          const bool on_b = bb(i) == vh;
          if (!on_b && ba(i) != vh) continue;
          // The impulse acts +P on b and -P on a (normal from a to b), as in vesselContactLoad.
          const Eigen::Vector3d p = pn(i) * load3(n, i) + p1(i) * load3(t1, i) + p2(i) * load3(t2, i);
          const Eigen::Vector3d f = on_b ? p : Eigen::Vector3d(-p);
          const Eigen::Vector3d point_m = on_b ? load3(pb, i) : load3(pa, i);
          const Eigen::Vector3d outward = on_b ? Eigen::Vector3d(-load3(n, i)) : load3(n, i);
          const BodyHandle other = on_b ? ba(i) : bb(i);
          if (!isRigid(other)) {
            const double h_m = thickness(static_cast<Index>(handleIndex(other)));
            s[point_m.z() < -h_m ? kSubmerged : kPieces] += f;
          } else if (is_sheet(static_cast<Index>(handleIndex(other)))) {
            s[kSheet] += f;
          }
          if (std::isfinite(limit(i)) && pn(i) >= limit(i) * (1 - 1e-9)) s[kLimited] += f;
          // Forward of the shoulder every face is bow or shoulder (an icebreaker's stem slopes at 20-30 deg, so
          // its faces look down); aft of it a face that looks down is the bottom.
          const double x_m = (to_body * (point_m - com_m)).x();
          if (x_m >= regions.bow_x_m) s[kBow] += f;
          else if (x_m >= regions.shoulder_x_m) s[kShoulder] += f;
          else s[outward.z() < HullRegions::kBottomNormalZ ? kBottom : kSide] += f;
        }
        return s;
      },
      [](const Parts& x, const Parts& y) {
        Parts z;
        for (int k = 0; k < kParts; ++k) z[static_cast<std::size_t>(k)] = x[static_cast<std::size_t>(k)] + y[static_cast<std::size_t>(k)];
        return z;
      });
  const double inv_dt = 1.0 / dt_s;
  out.sheet_N = sum[kSheet] * inv_dt;
  out.pieces_N = sum[kPieces] * inv_dt;
  out.submerged_N = sum[kSubmerged] * inv_dt;
  out.limited_N = sum[kLimited] * inv_dt;
  out.bow_N = sum[kBow] * inv_dt;
  out.shoulder_N = sum[kShoulder] * inv_dt;
  out.side_N = sum[kSide] * inv_dt;
  out.bottom_N = sum[kBottom] * inv_dt;
  return out;
}

}  // namespace icetank
