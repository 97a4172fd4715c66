#include "kernels/world/floes.hpp"

#include "kernels/detail/floating_prism.hpp"
#include "kernels/geometry/polygon.hpp"
#include "kernels/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace icetank {

namespace {

// Process-wide source of layout stamps: every change of any FloeBuffers' floe set takes the next one, so no
// two layouts share a stamp (a cache built for another world, or for this one before a fracture, is stale).
std::uint64_t newLayoutStamp() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

// Stable in-place compaction of one per-floe column: keep[i] says whether row i survives. Rows only move
// towards lower indices, so a forward pass is safe.
template <class V>
void compactRows(const V& v, const std::vector<std::int64_t>& keep_rows) {
  const std::int64_t n = static_cast<std::int64_t>(keep_rows.size());
  for (std::int64_t w = 0; w < n; ++w) {
    const std::int64_t r = keep_rows[static_cast<std::size_t>(w)];
    if (r == w) continue;
    if constexpr (V::rank == 1) {
      v(w) = v(r);
    } else {
      for (std::size_t c = 0; c < v.extent(1); ++c) v(w, c) = v(r, c);
    }
  }
}

template <class V>
void growTo(V& v, std::int64_t n) {
  if (static_cast<std::int64_t>(v.extent(0)) < n) Kokkos::resize(v, static_cast<std::size_t>(n));
}

// Calls f(view) for every column that has one row per floe (B: FloeBuffers, const or not).
template <class B, class F>
void forEachFloeColumn(B& b, F&& f) {
  f(b.position_m); f(b.orientation); f(b.velocity_mps); f(b.angular_velocity_radps);
  f(b.inv_mass_perkg); f(b.inv_inertia_body_perkgm2); f(b.aabb_min_m); f(b.aabb_max_m);
  f(b.force_N); f(b.torque_Nm);
  f(b.thickness_m); f(b.area_m2); f(b.mass_kg); f(b.sigma_f_Pa); f(b.sigma_c_Pa); f(b.bounding_radius_m);
  f(b.waterplane_moments);
  f(b.material); f(b.generation); f(b.flags); f(b.id); f(b.parent_id); f(b.birth_time_s);
}

// The first `rows` rows of a column as one flat array (row-major), through a host copy so that a device
// build saves the same bytes.
template <class V>
void putRows(StateWriter& out, const V& v, std::int64_t rows) {
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  using T = typename V::non_const_value_type;
  const std::size_t cols = V::rank == 1 ? 1 : v.extent(1);
  std::vector<T> flat(static_cast<std::size_t>(rows) * cols);
  for (std::int64_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      if constexpr (V::rank == 1) flat[static_cast<std::size_t>(r)] = host(r);
      else flat[static_cast<std::size_t>(r) * cols + c] = host(r, c);
    }
  out.putVector(flat);
}

template <class V>
void getRows(StateReader& in, V& v, std::int64_t rows) {
  using T = typename V::non_const_value_type;
  const std::size_t cols = V::rank == 1 ? 1 : v.extent(1);
  // A count taken from corrupt offsets must not size a buffer beyond what the stream can hold.
  if (rows < 0 || static_cast<std::uint64_t>(rows) > in.remaining() / (cols * sizeof(T)))
    in.fail(std::string(v.label()) + ": " + std::to_string(rows) + " rows do not fit the bytes left");
  growTo(v, rows);
  std::vector<T> flat(static_cast<std::size_t>(rows) * cols);
  in.getArray(flat.data(), flat.size());
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  for (std::int64_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      if constexpr (V::rank == 1) host(r) = flat[static_cast<std::size_t>(r)];
      else host(r, c) = flat[static_cast<std::size_t>(r) * cols + c];
    }
  Kokkos::deep_copy(v, host);
}

Eigen::Vector2d toBody(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double cos_t, double sin_t) {
  const Eigen::Vector2d d = p - c;
  return {cos_t * d.x() + sin_t * d.y(), -sin_t * d.x() + cos_t * d.y()};
}

}  // namespace

void FloeBuffers::reserveFloes(std::int64_t n) {
  if (n <= capacity()) return;
  const std::int64_t cap = std::max<std::int64_t>(n, capacity() + capacity() / 2 + 16);
  forEachFloeColumn(*this, [&](auto& v) { growTo(v, cap); });
  growTo(vertex_offset, cap + 1);
  growTo(piece_offset, cap + 1);
}

void FloeBuffers::reserve(std::int64_t n_floes, std::int64_t n_vertices) {
  if (n_floes > capacity()) {
    forEachFloeColumn(*this, [&](auto& v) { growTo(v, n_floes); });
    growTo(vertex_offset, n_floes + 1);
    growTo(piece_offset, n_floes + 1);
  }
  growTo(vertices_m, n_vertices);
}

std::int64_t FloeBuffers::append(const std::vector<FloeSpec>& specs, double time_s) {
  FloeBatch b;
  b.append = specs;
  return applyBatch(b, time_s);
}

std::int64_t FloeBuffers::applyBatch(const FloeBatch& batch, double time_s) {
  // 1. Which rows survive.
  std::vector<char> removed(static_cast<std::size_t>(count_), 0);
  for (std::int64_t r : batch.remove_indices) {
    if (r < 0 || r >= count_) throw std::out_of_range("FloeBuffers::applyBatch: floe index out of range");
    removed[static_cast<std::size_t>(r)] = 1;
  }
  std::vector<std::int64_t> keep;
  keep.reserve(static_cast<std::size_t>(count_));
  for (std::int64_t i = 0; i < count_; ++i)
    if (!removed[static_cast<std::size_t>(i)]) keep.push_back(i);

  // 2. Compact the vertex and piece buffers of the survivors (one forward pass each).
  std::uint32_t vw = 0, pw = 0, pvw = 0;
  std::vector<std::uint32_t> new_vertex_offset(keep.size() + 1), new_piece_offset(keep.size() + 1);
  std::vector<std::uint32_t> new_piece_vertex_offset;
  new_piece_vertex_offset.reserve(piece_vertex_offset.extent(0));
  for (std::size_t w = 0; w < keep.size(); ++w) {
    const std::int64_t r = keep[w];
    new_vertex_offset[w] = vw;
    for (std::uint32_t k = vertex_offset(r); k < vertex_offset(r + 1); ++k, ++vw) {
      vertices_m(vw, 0) = vertices_m(k, 0);
      vertices_m(vw, 1) = vertices_m(k, 1);
    }
    new_piece_offset[w] = pw;
    for (std::uint32_t p = piece_offset(r); p < piece_offset(r + 1); ++p, ++pw) {
      new_piece_vertex_offset.push_back(pvw);
      for (std::uint32_t k = piece_vertex_offset(p); k < piece_vertex_offset(p + 1); ++k, ++pvw) {
        piece_vertices_m(pvw, 0) = piece_vertices_m(k, 0);
        piece_vertices_m(pvw, 1) = piece_vertices_m(k, 1);
      }
    }
  }
  forEachFloeColumn(*this, [&](auto& v) { compactRows(v, keep); });
  count_ = static_cast<std::int64_t>(keep.size());

  // 3. Append the new floes.
  std::size_t add_vertices = 0, add_pieces = 0, add_piece_vertices = 0;
  for (const FloeSpec& s : batch.append) {
    if (s.outline_world_m.size() < 3) throw std::invalid_argument("FloeSpec: outline needs at least 3 vertices");
    add_vertices += s.outline_world_m.size();
    add_pieces += s.convex_pieces_world_m.size();
    for (const auto& p : s.convex_pieces_world_m) add_piece_vertices += p.size();
  }
  const std::int64_t n_new = count_ + static_cast<std::int64_t>(batch.append.size());
  reserveFloes(n_new);
  growTo(vertices_m, static_cast<std::int64_t>(vw + add_vertices));
  growTo(piece_vertices_m, static_cast<std::int64_t>(pvw + add_piece_vertices));
  growTo(piece_vertex_offset, static_cast<std::int64_t>(pw + add_pieces + 1));
  for (std::size_t w = 0; w < keep.size(); ++w) {
    vertex_offset(static_cast<std::int64_t>(w)) = new_vertex_offset[w];
    piece_offset(static_cast<std::int64_t>(w)) = new_piece_offset[w];
  }
  for (std::size_t p = 0; p < new_piece_vertex_offset.size(); ++p)
    piece_vertex_offset(static_cast<std::int64_t>(p)) = new_piece_vertex_offset[p];

  std::int64_t i = count_;
  for (const FloeSpec& s : batch.append) {
    Polygon2 outline = s.outline_world_m;
    if (signedArea(outline) < 0) std::reverse(outline.begin(), outline.end());
    const PrismMassProperties mp = prismMassProperties(outline, s.thickness_m, s.density_kgpm3);
    const double ct = std::cos(mp.principal_angle_rad), st = std::sin(mp.principal_angle_rad);
    vertex_offset(i) = vw;
    double r2 = 0;
    Eigen::Vector2d box_lo = Eigen::Vector2d::Constant(1e300), box_hi = Eigen::Vector2d::Constant(-1e300);
    for (const auto& p : outline) {
      const Eigen::Vector2d b = toBody(p, mp.centroid_m, ct, st);
      vertices_m(vw, 0) = b.x();
      vertices_m(vw, 1) = b.y();
      r2 = std::max(r2, b.squaredNorm());
      box_lo = box_lo.cwiseMin(b);
      box_hi = box_hi.cwiseMax(b);
      ++vw;
    }
    const std::uint32_t first = vertex_offset(i);
    const detail::OutlineMoments om = detail::outlineMoments(
        [&](int k) { return load2(vertices_m, first + static_cast<std::uint32_t>(k)); }, static_cast<int>(vw - first));
    waterplane_moments(i, 0) = om.ixx_m4;
    waterplane_moments(i, 1) = om.iyy_m4;
    waterplane_moments(i, 2) = om.perimeter_m;
    waterplane_moments(i, 3) = om.lx_m2;
    waterplane_moments(i, 4) = om.ly_m2;
    waterplane_moments(i, 5) = ((box_hi - box_lo).sum() + s.thickness_m) / 3.0;
    piece_offset(i) = pw;
    for (const auto& piece : s.convex_pieces_world_m) {
      piece_vertex_offset(pw) = pvw;
      Polygon2 pc = piece;
      if (signedArea(pc) < 0) std::reverse(pc.begin(), pc.end());
      for (const auto& p : pc) {
        const Eigen::Vector2d b = toBody(p, mp.centroid_m, ct, st);
        piece_vertices_m(pvw, 0) = b.x();
        piece_vertices_m(pvw, 1) = b.y();
        ++pvw;
      }
      ++pw;
    }
    position_m(i, 0) = mp.centroid_m.x();
    position_m(i, 1) = mp.centroid_m.y();
    position_m(i, 2) = s.center_z_m;
    storeQuat(orientation, i, Eigen::Quaterniond(Eigen::AngleAxisd(mp.principal_angle_rad, Eigen::Vector3d::UnitZ())));
    store3(velocity_mps, i, s.velocity_mps);
    store3(angular_velocity_radps, i, s.angular_velocity_radps);
    inv_mass_perkg(i) = 1.0 / mp.mass_kg;
    store3(inv_inertia_body_perkgm2, i, mp.principal_inertia_kgm2.cwiseInverse());
    store3(force_N, i, Eigen::Vector3d::Zero());
    store3(torque_Nm, i, Eigen::Vector3d::Zero());
    thickness_m(i) = s.thickness_m;
    area_m2(i) = mp.area_m2;
    mass_kg(i) = mp.mass_kg;
    sigma_f_Pa(i) = s.sigma_f_Pa;
    sigma_c_Pa(i) = s.sigma_c_Pa;
    bounding_radius_m(i) = std::sqrt(r2 + 0.25 * s.thickness_m * s.thickness_m);
    material(i) = s.material;
    generation(i) = s.generation;
    flags(i) = s.flags | (s.convex_pieces_world_m.empty() ? 0u : static_cast<std::uint32_t>(kFloeConcave));
    id(i) = next_id_++;
    parent_id(i) = s.parent_id;
    birth_time_s(i) = time_s;
    ++i;
  }
  count_ = n_new;
  vertex_offset(count_) = vw;
  piece_offset(count_) = pw;
  piece_vertex_offset(pw) = pvw;
  layout_stamp_ = newLayoutStamp();
  updateAabbs();
  return count_;
}

std::vector<Eigen::Vector2d> FloeBuffers::outlineWorld(std::int64_t i) const {
  const Eigen::Quaterniond q = loadQuat(orientation, i);
  const Eigen::Vector3d p = load3(position_m, i);
  std::vector<Eigen::Vector2d> out;
  out.reserve(vertexCount(i));
  for (std::uint32_t k = vertex_offset(i); k < vertex_offset(i + 1); ++k) {
    const Eigen::Vector3d w = p + q * Eigen::Vector3d(vertices_m(k, 0), vertices_m(k, 1), 0.0);
    out.emplace_back(w.x(), w.y());
  }
  return out;
}

void FloeBuffers::updateAabbs() {
  // Copy members to locals before the kernel (Cabana style): the lambda captures Views, not `this`.
  const auto pos = position_m;
  const auto ori = orientation;
  const auto voff = vertex_offset;
  const auto verts = vertices_m;
  const auto thick = thickness_m;
  const auto lo = aabb_min_m;
  const auto hi = aabb_max_m;
  parallelFor("icetank::floes::aabb", count_, [=](Index i) {
    Eigen::Vector3d mn, mx;
    floeAabb(loadQuat(ori, i), load3(pos, i), thick(i), verts, voff(i), voff(i + 1), mn, mx);
    store3(lo, i, mn);
    store3(hi, i, mx);
  });
}

double FloeBuffers::bytesPerFloe() const {
  if (count_ == 0) return 0.0;
  double bytes = 0;
  forEachFloeColumn(const_cast<FloeBuffers&>(*this), [&](auto& v) { bytes += static_cast<double>(v.span() * sizeof(typename std::decay_t<decltype(v)>::value_type)); });
  bytes += static_cast<double>(vertices_m.span() * sizeof(double) + piece_vertices_m.span() * sizeof(double));
  bytes += static_cast<double>((vertex_offset.span() + piece_offset.span() + piece_vertex_offset.span()) * sizeof(std::uint32_t));
  return bytes / static_cast<double>(count_);
}

void FloeBuffers::saveState(StateWriter& out) const {
  out.section("floes");
  out.put(count_);
  out.put(next_id_);
  const std::int64_t n = count_;
  forEachFloeColumn(*this, [&](const auto& v) { putRows(out, v, n); });
  putRows(out, vertex_offset, n + 1);
  putRows(out, piece_offset, n + 1);
  const auto piece_offset_host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), piece_offset);
  const auto vertex_offset_host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vertex_offset);
  const std::int64_t pieces = piece_offset_host(n);
  putRows(out, piece_vertex_offset, pieces + 1);
  const auto pvo_host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), piece_vertex_offset);
  putRows(out, vertices_m, vertex_offset_host(n));
  putRows(out, piece_vertices_m, pvo_host(pieces));
}

void FloeBuffers::loadState(StateReader& in) {
  in.section("floes");
  const std::int64_t n = in.get<std::int64_t>();
  const FloeId next = in.get<FloeId>();
  // Every floe stores well over 8 bytes, so a count above remaining / 8 is corrupt: refuse it before the
  // buffers are sized for it.
  if (n < 0 || static_cast<std::uint64_t>(n) > in.remaining() / 8)
    in.fail("floe count " + std::to_string(n) + " does not fit the " + std::to_string(in.remaining()) + " bytes left");
  reserveFloes(n);
  forEachFloeColumn(*this, [&](auto& v) { getRows(in, v, n); });
  getRows(in, vertex_offset, n + 1);
  getRows(in, piece_offset, n + 1);
  const auto piece_offset_host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), piece_offset);
  const auto vertex_offset_host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vertex_offset);
  // The offsets must be non-decreasing from 0, or the outline reads below would index out of range.
  for (std::int64_t i = 0; i < n; ++i)
    if (vertex_offset_host(i + 1) < vertex_offset_host(i) || piece_offset_host(i + 1) < piece_offset_host(i))
      in.fail("the outline offsets of floe " + std::to_string(i) + " decrease");
  if ((vertex_offset_host(0) != 0 || piece_offset_host(0) != 0)) in.fail("the offsets do not start at 0");
  const std::int64_t pieces = piece_offset_host(n);
  getRows(in, piece_vertex_offset, pieces + 1);
  const auto pvo_host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), piece_vertex_offset);
  for (std::int64_t k = 0; k < pieces; ++k)
    if (pvo_host(k + 1) < pvo_host(k)) in.fail("the piece offsets of piece " + std::to_string(k) + " decrease");
  getRows(in, vertices_m, vertex_offset_host(n));
  getRows(in, piece_vertices_m, pvo_host(pieces));
  count_ = n;
  next_id_ = next;
  layout_stamp_ = newLayoutStamp();
}

}  // namespace icetank
