#include "kernels/world/world_state.hpp"

#include <array>
#include <string>

namespace icetank {

namespace {

void putVec3(StateWriter& out, const Eigen::Vector3d& v) { out.put(std::array<double, 3>{v.x(), v.y(), v.z()}); }
Eigen::Vector3d getVec3(StateReader& in) {
  const auto a = in.get<std::array<double, 3>>();
  return {a[0], a[1], a[2]};
}

void putPolygon(StateWriter& out, const Polygon2& p) {
  std::vector<double> xy;
  xy.reserve(2 * p.size());
  for (const auto& v : p) xy.insert(xy.end(), {v.x(), v.y()});
  out.putVector(xy);
}
Polygon2 getPolygon(StateReader& in) {
  const std::vector<double> xy = in.getVector<double>();
  if (xy.size() % 2 != 0) in.fail("a polygon with an odd number of coordinates");
  Polygon2 p(xy.size() / 2);
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = {xy[2 * k], xy[2 * k + 1]};
  return p;
}

}  // namespace

void saveWorldState(StateWriter& out, const World& world) {
  out.section("world");
  out.put(world.time_s);
  out.put(world.step);
  putVec3(out, world.env.current_mps);
  world.floes.saveState(out);
  out.section("rigid_bodies");
  out.put(static_cast<std::uint64_t>(world.bodies.size()));
  for (const RigidBody& b : world.bodies) {
    putVec3(out, b.position_m);
    out.put(std::array<double, 4>{b.orientation.x(), b.orientation.y(), b.orientation.z(), b.orientation.w()});
    putVec3(out, b.velocity_mps);
    putVec3(out, b.angular_velocity_radps);
    putVec3(out, b.force_N);
    putVec3(out, b.torque_Nm);
    putVec3(out, b.aabb_min_m);
    putVec3(out, b.aabb_max_m);
  }
  out.section("level_ice");
  out.put(static_cast<std::uint64_t>(world.level_ice.size()));
  for (const LevelIce& sheet : world.level_ice) {
    putPolygon(out, sheet.outline_m);
    out.put(static_cast<std::uint64_t>(sheet.convex_pieces_m.size()));
    for (const Polygon2& piece : sheet.convex_pieces_m) putPolygon(out, piece);
  }
}

void loadWorldState(StateReader& in, World& world) {
  in.section("world");
  in.get(world.time_s);
  in.get(world.step);
  world.env.current_mps = getVec3(in);
  world.floes.loadState(in);
  // The material table comes from the scenario, not the stream: a stored index past it is a corrupt or
  // foreign checkpoint (input), refused here so that the kernels may assert it (kernels/dynamics/fluid_forces.hpp).
  for (std::int64_t i = 0; i < world.floes.size(); ++i)
    if (world.floes.material(i) >= world.ice_materials.size())
      in.fail("floe " + std::to_string(world.floes.id(i)) + " names material " +
              std::to_string(world.floes.material(i)) + "; the scenario builds " +
              std::to_string(world.ice_materials.size()));
  in.section("rigid_bodies");
  const auto bodies = in.get<std::uint64_t>();
  if (bodies != world.bodies.size())
    in.fail(std::to_string(bodies) + " rigid bodies stored, the scenario builds " + std::to_string(world.bodies.size()));
  for (RigidBody& b : world.bodies) {
    b.position_m = getVec3(in);
    const auto q = in.get<std::array<double, 4>>();
    b.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
    b.velocity_mps = getVec3(in);
    b.angular_velocity_radps = getVec3(in);
    b.force_N = getVec3(in);
    b.torque_Nm = getVec3(in);
    b.aabb_min_m = getVec3(in);
    b.aabb_max_m = getVec3(in);
  }
  in.section("level_ice");
  const auto sheets = in.get<std::uint64_t>();
  if (sheets != world.level_ice.size())
    in.fail(std::to_string(sheets) + " level ice sheets stored, the scenario builds " +
            std::to_string(world.level_ice.size()));
  for (LevelIce& sheet : world.level_ice) {
    sheet.outline_m = getPolygon(in);
    const auto pieces = in.get<std::uint64_t>();
    if (pieces > (std::uint64_t(1) << 24)) in.fail("too many convex pieces: " + std::to_string(pieces));
    sheet.convex_pieces_m.clear();
    for (std::uint64_t k = 0; k < pieces; ++k) sheet.convex_pieces_m.push_back(getPolygon(in));
  }
}

}  // namespace icetank
