#include "solver/detail/solver_bodies.hpp"

#include "kernels/atomic.hpp"
#include "kernels/parallel.hpp"

namespace icetank::solver_detail {

namespace {

template <class V>
void growTo(V& v, std::int64_t n) {
  if (static_cast<std::int64_t>(v.extent(0)) < n) {
    const std::int64_t cap = n + n / 2 + 16;   // geometric: no reallocation once the count is stable
    Kokkos::resize(v, static_cast<std::size_t>(cap));
  }
}

// R diag(d) R^T, stored (xx, yy, zz, xy, xz, yz).
template <class S>
ICETANK_KERNEL void storeWorldInertia(const S& s, std::int64_t i, const Eigen::Matrix3d& R, const Eigen::Vector3d& d) {
  const Eigen::Matrix3d m = R * d.asDiagonal() * R.transpose();
  s(i, 0) = m(0, 0);
  s(i, 1) = m(1, 1);
  s(i, 2) = m(2, 2);
  s(i, 3) = m(0, 1);
  s(i, 4) = m(0, 2);
  s(i, 5) = m(1, 2);
}

}  // namespace

void SolverBodies::growRows(std::int64_t n) {
  growTo(x_m, n);
  growTo(v_mps, n);
  growTo(w_radps, n);
  growTo(inv_mass_perkg, n);
  growTo(inv_inertia_perkgm2, n);
  growTo(dynamic, n);
  growTo(dv_load_mps, n);
  growTo(dw_load_radps, n);
}

void SolverBodies::gather(const World& world, const ContactBuffers& contacts,
                          const std::vector<BodyHandle>& joint_bodies, double dt_s) {
  // Active floes, ascending, in O(N + C) parallel work: mark the floes of the contacts and joints in
  // floe_slot (0/1), then compact the marks by a blocked scan (counts per fixed block, serial scan of the
  // block counts, fill): the same order at any thread count.
  const std::int64_t n_floes = world.floes.size();
  growTo(floe_slot, n_floes);
  const auto slot = floe_slot;
  parallelFor("icetank::solver::active_clear", n_floes, [=](Index i) { slot(i) = 0; });
  const auto ca = contacts.body_a, cb = contacts.body_b;
  parallelFor("icetank::solver::active_mark", contacts.size(), [=](Index r) {
    // Every writer stores the same value; relaxed atomic stores keep that race well defined.
    for (const BodyHandle h : {ca(r), cb(r)})
      if (!isRigid(h)) atomicStoreRelaxed(&slot(static_cast<std::int64_t>(h)), std::int32_t{1});
  });
  for (const BodyHandle h : joint_bodies)
    if (!isRigid(h)) slot(static_cast<std::int64_t>(h)) = 1;
  constexpr Index kBlock = 4096;
  const Index n_blocks = (n_floes + kBlock - 1) / kBlock;
  growTo(block_offset_, n_blocks + 1);
  const auto block_offset = block_offset_;
  block_offset(0) = 0;
  parallelForBlocks("icetank::solver::active_count", n_floes, kBlock, [=](Index b, Index e) {
    std::int64_t c = 0;
    for (Index i = b; i < e; ++i) c += slot(i);
    block_offset(b / kBlock + 1) = c;
  });
  for (Index k = 0; k < n_blocks; ++k) block_offset(k + 1) += block_offset(k);

  floes = block_offset(n_blocks);
  rigid = static_cast<std::int64_t>(world.bodies.size());
  copies = 0;
  const std::int64_t n = floes + rigid;
  growRows(n);
  growTo(floe_index, floes);
  const auto index = floe_index;
  parallelForBlocks("icetank::solver::active_fill", n_floes, kBlock, [=](Index b, Index e) {
    std::int64_t k = block_offset(b / kBlock);
    for (Index i = b; i < e; ++i)
      if (slot(i)) {
        index(k) = static_cast<std::uint32_t>(i);
        slot(i) = static_cast<std::int32_t>(k++);
      }
  });

  const FloeBuffers& f = world.floes;
  const auto fx = f.position_m, fv = f.velocity_mps, fw = f.angular_velocity_radps;
  const auto fq = f.orientation;
  const auto fim = f.inv_mass_perkg;
  const auto fii = f.inv_inertia_body_perkgm2;
  const auto x = x_m, v = v_mps, w = w_radps;
  const auto im = inv_mass_perkg;
  const auto ii = inv_inertia_perkgm2;
  const auto dyn = dynamic;
  const auto ff = f.force_N, ft = f.torque_Nm;
  const auto dvl = dv_load_mps, dwl = dw_load_radps;
  parallelFor("icetank::solver::gather_floes", floes, [=](Index k) {
    const std::uint32_t i = index(k);
    for (int c = 0; c < 3; ++c) {
      x(k, c) = fx(i, c);
      v(k, c) = fv(i, c);
      w(k, c) = fw(i, c);
    }
    im(k) = fim(i);
    dyn(k) = fim(i) > 0 ? 1 : 0;
    storeWorldInertia(ii, k, loadQuat(fq, i).toRotationMatrix(), load3(fii, i));
    store3(dvl, k, (dt_s * fim(i)) * load3(ff, i));
    store3(dwl, k, dt_s * symMul(ii, k, load3(ft, i)));
  });
  for (std::int64_t j = 0; j < rigid; ++j) {
    const RigidBody& b = world.bodies[static_cast<std::size_t>(j)];
    const std::int64_t i = floes + j;
    store3(x, i, b.position_m);
    store3(v, i, b.velocity_mps);
    store3(w, i, b.angular_velocity_radps);
    const bool d = b.isDynamic() && b.inv_mass_perkg > 0;
    im(i) = d ? b.inv_mass_perkg : 0.0;
    dyn(i) = d ? 1 : 0;
    storeWorldInertia(ii, i, b.orientation.toRotationMatrix(),
                      d ? b.inv_inertia_body_perkgm2 : Eigen::Vector3d::Zero());
    store3(dvl, i, (dt_s * im(i)) * b.force_N);
    store3(dwl, i, dt_s * symMul(ii, i, b.torque_Nm));
  }
}

void SolverBodies::makeCopies(std::int64_t of, std::int64_t k) {
  copies = k;
  const std::int64_t n = floes + rigid + k;
  growRows(n);
  const double scale = static_cast<double>(k);
  for (std::int64_t c = floes + rigid; c < n; ++c) {
    for (int j = 0; j < 3; ++j) {
      x_m(c, j) = x_m(of, j);
      v_mps(c, j) = v_mps(of, j);
      w_radps(c, j) = w_radps(of, j);
      dv_load_mps(c, j) = dv_load_mps(of, j);
      dw_load_radps(c, j) = dw_load_radps(of, j);
    }
    inv_mass_perkg(c) = scale * inv_mass_perkg(of);
    for (int j = 0; j < 6; ++j) inv_inertia_perkgm2(c, j) = scale * inv_inertia_perkgm2(of, j);
    dynamic(c) = dynamic(of);
  }
}

void SolverBodies::averageCopies(std::int64_t of, const Vec3Buffer& v_mps, const Vec3Buffer& w_radps) const {
  if (copies <= 0) return;
  const std::int64_t first = floes + rigid;
  // Serial, in copy order: the average is the same bits at any thread count.
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  for (std::int64_t c = first; c < first + copies; ++c) {
    v += load3(v_mps, c);
    w += load3(w_radps, c);
  }
  v /= static_cast<double>(copies);
  w /= static_cast<double>(copies);
  store3(v_mps, of, v);
  store3(w_radps, of, w);
  for (std::int64_t c = first; c < first + copies; ++c) {
    store3(v_mps, c, v);
    store3(w_radps, c, w);
  }
}

void SolverBodies::scatterVelocities(World& world) const {
  FloeBuffers& f = world.floes;
  const auto fv = f.velocity_mps, fw = f.angular_velocity_radps;
  const auto v = v_mps, w = w_radps;
  const auto dyn = dynamic;
  const auto index = floe_index;
  parallelFor("icetank::solver::scatter_floes", floes, [=](Index k) {
    if (!dyn(k)) return;
    const std::uint32_t i = index(k);
    for (int c = 0; c < 3; ++c) {
      fv(i, c) = v(k, c);
      fw(i, c) = w(k, c);
    }
  });
  for (std::int64_t j = 0; j < rigid; ++j) {
    RigidBody& b = world.bodies[static_cast<std::size_t>(j)];
    if (!dynamic(floes + j)) continue;
    b.velocity_mps = load3(v, floes + j);
    b.angular_velocity_radps = load3(w, floes + j);
  }
}

}  // namespace icetank::solver_detail
