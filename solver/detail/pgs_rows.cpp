#include "solver/detail/pgs_rows.hpp"

#include "kernels/parallel.hpp"

namespace icetank::solver_detail {

namespace {

template <class V>
void growTo(V& v, std::int64_t n) {
  if (static_cast<std::int64_t>(v.extent(0)) < n)
    Kokkos::resize(v, static_cast<std::size_t>(n + n / 2 + 16));   // geometric: settles after a few steps
}

template <class V>
void copy3(const V& to, std::int64_t j, const V& from, std::int64_t i) {
  to(j, 0) = from(i, 0);
  to(j, 1) = from(i, 1);
  to(j, 2) = from(i, 2);
}

}  // namespace

void buildPgsRows(const Colouring& colouring, const ContactRows& rows, const ContactBuffers& contacts,
                  const SolverBodies& bodies, PgsRows& out) {
  const std::int64_t coloured = static_cast<std::int64_t>(colouring.order.size());
  const std::int64_t slots = coloured + static_cast<std::int64_t>(colouring.sequential.size());
  out.slots = slots;
  out.colour_begin.assign(colouring.colour_offset.begin(), colouring.colour_offset.end());
  if (out.colour_begin.empty()) out.colour_begin.push_back(0);
  growTo(out.body_a, slots);
  growTo(out.body_b, slots);
  growTo(out.first, slots + 1);
  growTo(out.change_Ns, slots);
  growTo(out.scale_Ns, slots);
  // Count, scan, fill: slot s holds manifold order[s] (then sequential[s - coloured]).
  const auto manifold_of = [&](std::int64_t s) {
    return s < coloured ? colouring.order[static_cast<std::size_t>(s)]
                        : colouring.sequential[static_cast<std::size_t>(s - coloured)];
  };
  const auto off = rows.manifold_offset;
  std::int64_t total = 0;
  for (std::int64_t s = 0; s < slots; ++s) {
    const std::int64_t m = manifold_of(s);
    out.first(s) = total;
    out.body_a(s) = rows.body_a(m);
    out.body_b(s) = rows.body_b(m);
    out.change_Ns(s) = 0;
    out.scale_Ns(s) = 0;
    total += off(m + 1) - off(m);
  }
  out.first(slots) = total;
  out.contacts = total;
  growTo(out.contact, total);
  growTo(out.n, total);
  growTo(out.t1, total);
  growTo(out.t2, total);
  growTo(out.ra_m, total);
  growTo(out.rb_m, total);
  growTo(out.response_a, total);
  growTo(out.response_b, total);
  growTo(out.normal_mass_kg, total);
  growTo(out.tangent_mass_kg, total);
  growTo(out.axis_mass_kg, total);
  growTo(out.mu, total);
  growTo(out.target_vn_mps, total);
  growTo(out.limit_Ns, total);
  growTo(out.pn, total);
  growTo(out.pt1, total);
  growTo(out.pt2, total);

  const PgsRows& o = out;
  const auto first = o.first, contact = o.contact;
  const auto n = o.n, t1 = o.t1, t2 = o.t2, ra = o.ra_m, rb = o.rb_m;
  const auto ka = o.response_a, kb = o.response_b;
  const auto body_a = o.body_a, body_b = o.body_b;
  const auto ii = bodies.inv_inertia_perkgm2;
  const auto dyn = bodies.dynamic;
  const auto nmass = o.normal_mass_kg, tmass = o.tangent_mass_kg;
  const auto amass = o.axis_mass_kg;
  const auto mu = o.mu, target = o.target_vn_mps, limit = o.limit_Ns;
  const auto cn = contacts.normal, ct1 = contacts.tangent1, ct2 = contacts.tangent2;
  const auto rra = rows.ra_m, rrb = rows.rb_m;
  const auto rnm = rows.normal_mass_kg, rtm = rows.tangent_mass_kg;
  const auto ram = rows.axis_mass_kg;
  const auto rmu = rows.mu, rtarget = rows.target_vn_mps, climit = contacts.impulse_limit_Ns;
  const std::int64_t* const order = colouring.order.data();
  const std::int64_t* const sequential = colouring.sequential.data();
  parallelFor("icetank::solver::pgs_rows", slots, [=](Index s) {
    const std::int64_t m = s < coloured ? order[s] : sequential[s - coloured];
    const std::int64_t a = body_a(s), b = body_b(s);
    std::int64_t j = first(s);
    for (std::int64_t i = off(m); i < off(m + 1); ++i, ++j) {
      contact(j) = i;
      copy3(n, j, cn, i);
      copy3(t1, j, ct1, i);
      copy3(t2, j, ct2, i);
      copy3(ra, j, rra, i);
      copy3(rb, j, rrb, i);
      nmass(j) = rnm(i);
      tmass(j) = rtm(i);
      amass(j, 0) = ram(i, 0);
      amass(j, 1) = ram(i, 1);
      mu(j) = rmu(i);
      target(j) = rtarget(i);
      limit(j) = climit(i);
      // I^-1 (r x d) for d = n, t1, t2 (symMul of the world inverse inertia), zero for a body without impulses.
      const Eigen::Vector3d r_a = load3(rra, i), r_b = load3(rrb, i);
      const Eigen::Vector3d d[3] = {load3(cn, i), load3(ct1, i), load3(ct2, i)};
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d ga = dyn(a) ? symMul(ii, a, r_a.cross(d[k])) : Eigen::Vector3d::Zero();
        const Eigen::Vector3d gb = dyn(b) ? symMul(ii, b, r_b.cross(d[k])) : Eigen::Vector3d::Zero();
        for (int c = 0; c < 3; ++c) {
          ka(j, 3 * k + c) = ga[c];
          kb(j, 3 * k + c) = gb[c];
        }
      }
    }
  });
}

void loadPgsImpulses(PgsRows& rows, const ContactBuffers& contacts) {
  const auto contact = rows.contact;
  const auto pn = rows.pn, pt1 = rows.pt1, pt2 = rows.pt2;
  const auto cn = contacts.impulse_normal_Ns, c1 = contacts.impulse_tangent1_Ns, c2 = contacts.impulse_tangent2_Ns;
  parallelFor("icetank::solver::pgs_load_impulses", rows.contacts, [=](Index j) {
    const std::int64_t i = contact(j);
    pn(j) = cn(i);
    pt1(j) = c1(i);
    pt2(j) = c2(i);
  });
}

void storePgsImpulses(const PgsRows& rows, ContactBuffers& contacts) {
  const auto contact = rows.contact;
  const auto pn = rows.pn, pt1 = rows.pt1, pt2 = rows.pt2;
  const auto cn = contacts.impulse_normal_Ns, c1 = contacts.impulse_tangent1_Ns, c2 = contacts.impulse_tangent2_Ns;
  parallelFor("icetank::solver::pgs_store_impulses", rows.contacts, [=](Index j) {
    const std::int64_t i = contact(j);
    cn(i) = pn(j);
    c1(i) = pt1(j);
    c2(i) = pt2(j);
  });
}

}  // namespace icetank::solver_detail
