#include "solver/detail/pgs_rows.hpp"

#include "kernels/buffer.hpp"
#include "kernels/parallel.hpp"

namespace icetank::solver_detail {

namespace {

ICETANK_KERNEL void put3(double* r, int c, const Eigen::Vector3d& x) {
  r[c] = x.x();
  r[c + 1] = x.y();
  r[c + 2] = x.z();
}

}  // namespace

void buildPgsRows(const Colouring& colouring, const Buffer<std::int64_t>& slot_manifold, const ContactRows& rows,
                  const ContactBuffers& contacts, const SolverBodies& bodies, PgsRows& out) {
  const std::int64_t coloured = static_cast<std::int64_t>(colouring.order.size());
  const std::int64_t slots = coloured + static_cast<std::int64_t>(colouring.sequential.size());
  out.slots = slots;
  out.colour_begin.assign(colouring.colour_offset.begin(), colouring.colour_offset.end());
  if (out.colour_begin.empty()) out.colour_begin.push_back(0);
  growWithHeadroom(out.manifold, slots + 1);
  growWithHeadroom(out.change_scale_Ns, slots);
  // Count, scan, fill: slot s holds manifold slot_manifold(s) (order[s], then sequential[s - coloured]).
  const Buffer<std::int64_t> slot_m = slot_manifold;   // by value into the kernel below
  const auto off = rows.manifold_offset;
  const auto manifold = out.manifold;
  std::int64_t total = 0;
  for (std::int64_t s = 0; s < slots; ++s) {
    const std::int64_t m = slot_m(s);
    manifold(s, 0) = rows.body_a(m);
    manifold(s, 1) = rows.body_b(m);
    manifold(s, 2) = total;
    for (int c = 0; c < 3; ++c) out.change_scale_Ns(s, c) = 0;
    total += off(m + 1) - off(m);
  }
  manifold(slots, 0) = manifold(slots, 1) = -1;
  manifold(slots, 2) = total;
  out.contacts = total;
  growWithHeadroom(out.contact, total);
  growWithHeadroom(out.row, total);
  growWithHeadroom(out.impulse_Ns, total);

  const auto contact = out.contact;
  const auto row = out.row;
  const auto cn = contacts.normal, ct1 = contacts.tangent1, ct2 = contacts.tangent2;
  const auto rra = rows.ra_m, rrb = rows.rb_m;
  const auto rnm = rows.normal_mass_kg, rtm = rows.tangent_mass_kg;
  const auto ram = rows.axis_mass_kg;
  const auto rmu = rows.mu, rtarget = rows.target_vn_mps, climit = contacts.impulse_limit_Ns;
  const auto ii = bodies.inv_inertia_perkgm2;
  const auto dyn = bodies.dynamic;
  parallelFor("icetank::solver::pgs_rows", slots, [=](Index s) {
    using R = PgsRow;
    const std::int64_t m = slot_m(s);
    const std::int64_t a = manifold(s, 0), b = manifold(s, 1);
    std::int64_t j = manifold(s, 2);
    for (std::int64_t i = off(m); i < off(m + 1); ++i, ++j) {
      contact(j) = i;
      double* r = &row(j, 0);
      const Eigen::Vector3d r_a = load3(rra, i), r_b = load3(rrb, i);
      const Eigen::Vector3d d[3] = {load3(cn, i), load3(ct1, i), load3(ct2, i)};
      for (int k = 0; k < 3; ++k) {
        put3(r, R::kN + 3 * k, d[k]);
        // I^-1 (r x d) (symMul of the world inverse inertia), zero for a body without impulses.
        put3(r, R::kKa + 3 * k, dyn(a) ? symMul(ii, a, r_a.cross(d[k])) : Eigen::Vector3d::Zero());
        put3(r, R::kKb + 3 * k, dyn(b) ? symMul(ii, b, r_b.cross(d[k])) : Eigen::Vector3d::Zero());
      }
      put3(r, R::kRa, r_a);
      put3(r, R::kRb, r_b);
      r[R::kNormalMass] = rnm(i);
      r[R::kTangentMass] = rtm(i);
      r[R::kAxisMass] = ram(i, 0);
      r[R::kAxisMass + 1] = ram(i, 1);
      r[R::kMu] = rmu(i);
      r[R::kTarget] = rtarget(i);
      r[R::kLimit] = climit(i);
    }
  });
}

void loadPgsImpulses(PgsRows& rows, const ContactBuffers& contacts) {
  const auto contact = rows.contact;
  const auto p = rows.impulse_Ns;
  const auto cn = contacts.impulse_normal_Ns, c1 = contacts.impulse_tangent1_Ns, c2 = contacts.impulse_tangent2_Ns;
  parallelFor("icetank::solver::pgs_load_impulses", rows.contacts, [=](Index j) {
    const std::int64_t i = contact(j);
    p(j, 0) = cn(i);
    p(j, 1) = c1(i);
    p(j, 2) = c2(i);
  });
}

void storePgsImpulses(const PgsRows& rows, ContactBuffers& contacts) {
  const auto contact = rows.contact;
  const auto p = rows.impulse_Ns;
  const auto cn = contacts.impulse_normal_Ns, c1 = contacts.impulse_tangent1_Ns, c2 = contacts.impulse_tangent2_Ns;
  parallelFor("icetank::solver::pgs_store_impulses", rows.contacts, [=](Index j) {
    const std::int64_t i = contact(j);
    cn(i) = p(j, 0);
    c1(i) = p(j, 1);
    c2(i) = p(j, 2);
  });
}

}  // namespace icetank::solver_detail
