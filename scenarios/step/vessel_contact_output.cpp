// The vessel's contacts as an output record (scenarios/step/vessel_contact_output.hpp).
#include "scenarios/step/vessel_contact_output.hpp"

#include <cmath>
#include <limits>

namespace icetank {

VesselContactRecord collectVesselContacts(const World& world, const ContactBuffers& c, double dt_s) {
  VesselContactRecord r;
  if (world.vessel < 0) return r;
  const BodyHandle vh = rigidHandle(static_cast<std::size_t>(world.vessel));
  const double inv_dt = 1.0 / dt_s;
  // Serial: a snapshot step's few hundred vessel contacts, in contact order (deterministic output).
  for (std::int64_t i = 0; i < c.size(); ++i) {
    const bool on_b = c.body_b(i) == vh;
    if (!on_b && c.body_a(i) != vh) continue;
    // The impulse acts +P on b and -P on a (normal from a to b), as in vesselContactLoad.
    const double sign = on_b ? 1.0 : -1.0;
    const Eigen::Vector3d n = sign * load3(c.normal, i);
    const Eigen::Vector3d friction =
        sign * inv_dt * (c.impulse_tangent1_Ns(i) * load3(c.tangent1, i) + c.impulse_tangent2_Ns(i) * load3(c.tangent2, i));
    const Eigen::Vector3d p = on_b ? load3(c.point_b_m, i) : load3(c.point_a_m, i);
    r.point_m.insert(r.point_m.end(), {p.x(), p.y(), p.z()});
    r.normal.insert(r.normal.end(), {n.x(), n.y(), n.z()});
    r.friction_force_N.insert(r.friction_force_N.end(), {friction.x(), friction.y(), friction.z()});
    r.normal_force_N.push_back(c.impulse_normal_Ns(i) * inv_dt);
    r.depth_m.push_back(c.depth_m(i));
    const double limit = c.impulse_limit_Ns(i);
    // The same test as the hull load split's ice_load_limited_N (solver/hull_load_split.cpp).
    r.crushing_limited.push_back(std::isfinite(limit) && c.impulse_normal_Ns(i) >= limit * (1 - 1e-9) ? 1 : 0);
    const BodyHandle other = on_b ? c.body_a(i) : c.body_b(i);
    std::uint64_t id = std::numeric_limits<std::uint64_t>::max();
    VesselContactRecord::Partner partner = VesselContactRecord::Other;
    if (!isRigid(other)) {
      partner = VesselContactRecord::Floe;
      id = world.floes.id(static_cast<std::int64_t>(handleIndex(other)));
    } else {
      const BodyRole role = world.bodies[handleIndex(other)].role;
      if (role == BodyRole::LevelIce) partner = VesselContactRecord::LevelIce;
      else if (role == BodyRole::Wall) partner = VesselContactRecord::Wall;
    }
    r.partner.push_back(partner);
    r.floe_id.push_back(id);
  }
  return r;
}

}  // namespace icetank
