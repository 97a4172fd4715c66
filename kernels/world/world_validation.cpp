#include "kernels/world/world_validation.hpp"

#include "kernels/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace icetank {

namespace {

// Host copies of the columns read here (no copy where the buffers already live on the host, as with Debian's
// Serial Kokkos); a device build validates the same bytes.
template <class V>
auto onHost(const V& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

[[noreturn]] void fail(const char* stage, const std::string& what) {
  throw WorldInvariantError(std::string("World invariant broken after stage '") + stage + "': " + what);
}

std::string floeName(std::uint64_t id, std::int64_t i) {
  return "floe id " + std::to_string(id) + " (index " + std::to_string(i) + ")";
}

template <class V>
bool rowFinite(const V& v, std::int64_t i) {
  for (std::size_t c = 0; c < v.extent(1); ++c)
    if (!std::isfinite(v(i, c))) return false;
  return true;
}

// One convex piece: at least 3 vertices, convex, counter-clockwise. Empty when it holds, else what breaks.
std::string pieceProblem(const Polygon2& p) {
  if (p.size() < 3) return "has " + std::to_string(p.size()) + " vertices (at least 3)";
  if (!isConvex(p)) return "is not convex";
  if (!isCounterClockwise(p)) return "is not counter-clockwise";
  return {};
}

void checkFloeOffsets(const FloeBuffers& f, const char* stage) {
  const std::int64_t n = f.size();
  const auto id = onHost(f.id);
  const auto voff = onHost(f.vertex_offset);
  const auto poff = onHost(f.piece_offset);
  const auto pvoff = onHost(f.piece_vertex_offset);
  if (n < 0 || n > f.capacity()) fail(stage, "floe count " + std::to_string(n) + " outside [0, capacity]");
  if (static_cast<std::int64_t>(voff.extent(0)) < n + 1 || static_cast<std::int64_t>(poff.extent(0)) < n + 1)
    fail(stage, "vertex_offset or piece_offset has fewer than count + 1 entries");
  if (voff(0) != 0) fail(stage, "vertex_offset(0) is " + std::to_string(voff(0)) + ", not 0");
  if (poff(0) != 0) fail(stage, "piece_offset(0) is " + std::to_string(poff(0)) + ", not 0");
  for (std::int64_t i = 0; i < n; ++i) {
    if (voff(i + 1) < voff(i) + 3)
      fail(stage, floeName(id(i), i) + ": vertex_offset not rising by at least 3 (" + std::to_string(voff(i)) +
                      " -> " + std::to_string(voff(i + 1)) + ")");
    if (poff(i + 1) < poff(i)) fail(stage, floeName(id(i), i) + ": piece_offset decreases");
  }
  if (voff(n) > f.vertices_m.extent(0)) fail(stage, "vertex_offset(count) lies past vertices_m");
  const std::uint32_t pieces = poff(n);
  if (pieces + 1 > pvoff.extent(0)) fail(stage, "piece_offset(count) lies past piece_vertex_offset");
  if (pvoff(0) != 0) fail(stage, "piece_vertex_offset(0) is not 0");
  for (std::uint32_t p = 0; p < pieces; ++p)
    if (pvoff(p + 1) < pvoff(p) + 3)
      fail(stage, "piece " + std::to_string(p) + ": piece_vertex_offset not rising by at least 3");
  if (pvoff(pieces) > f.piece_vertices_m.extent(0)) fail(stage, "piece_vertex_offset(pieces) lies past piece_vertices_m");
}

void checkFloeIds(const FloeBuffers& f, const char* stage) {
  const std::int64_t n = f.size();
  const auto id = onHost(f.id);
  std::vector<std::pair<FloeId, std::int64_t>> sorted(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) {
    if (id(i) >= f.nextId())
      fail(stage, floeName(id(i), i) + ": id not below nextId() = " + std::to_string(f.nextId()));
    sorted[static_cast<std::size_t>(i)] = {id(i), i};
  }
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 1; k < sorted.size(); ++k)
    if (sorted[k].first == sorted[k - 1].first)
      fail(stage, floeName(sorted[k].first, sorted[k].second) + ": id not unique (also index " +
                      std::to_string(sorted[k - 1].second) + ")");
}

void checkFloeShapes(const FloeBuffers& f, const char* stage) {
  const std::int64_t n = f.size();
  const auto id = onHost(f.id);
  const auto flags = onHost(f.flags);
  const auto voff = onHost(f.vertex_offset);
  const auto verts = onHost(f.vertices_m);
  const auto poff = onHost(f.piece_offset);
  const auto pvoff = onHost(f.piece_vertex_offset);
  const auto pverts = onHost(f.piece_vertices_m);
  Polygon2 p;
  for (std::int64_t i = 0; i < n; ++i) {
    const bool concave = (flags(i) & kFloeConcave) != 0;
    const std::uint32_t n_pieces = poff(i + 1) - poff(i);
    if (concave != (n_pieces > 0))
      fail(stage, floeName(id(i), i) + ": kFloeConcave is " + (concave ? "set" : "clear") + " but it has " +
                      std::to_string(n_pieces) + " convex pieces");
    if (!concave) {
      p.clear();
      for (std::uint32_t k = voff(i); k < voff(i + 1); ++k) p.emplace_back(verts(k, 0), verts(k, 1));
      const std::string why = pieceProblem(p);
      if (!why.empty()) fail(stage, floeName(id(i), i) + ": its outline (its one convex piece) " + why);
      continue;
    }
    for (std::uint32_t q = poff(i); q < poff(i + 1); ++q) {
      p.clear();
      for (std::uint32_t k = pvoff(q); k < pvoff(q + 1); ++k) p.emplace_back(pverts(k, 0), pverts(k, 1));
      const std::string why = pieceProblem(p);
      if (!why.empty())
        fail(stage, floeName(id(i), i) + ": convex piece " + std::to_string(q - poff(i)) + " " + why);
    }
  }
}

void checkFloeState(const World& w, const char* stage) {
  const FloeBuffers& f = w.floes;
  const std::int64_t n = f.size();
  const auto id = onHost(f.id);
  const auto pos = onHost(f.position_m), vel = onHost(f.velocity_mps), omega = onHost(f.angular_velocity_radps);
  const auto ori = onHost(f.orientation);
  const auto inv_inertia = onHost(f.inv_inertia_body_perkgm2);
  const auto mass = onHost(f.mass_kg), inv_mass = onHost(f.inv_mass_perkg);
  const auto material = onHost(f.material);
  for (std::int64_t i = 0; i < n; ++i) {
    const char* bad = nullptr;
    if (!rowFinite(pos, i)) bad = "position_m is not finite";
    else if (!rowFinite(ori, i)) bad = "orientation is not finite";
    else if (!rowFinite(vel, i)) bad = "velocity_mps is not finite";
    else if (!rowFinite(omega, i)) bad = "angular_velocity_radps is not finite";
    else if (!(std::isfinite(mass(i)) && mass(i) >= 0)) bad = "mass_kg is not finite and >= 0";
    else if (!(std::isfinite(inv_mass(i)) && inv_mass(i) >= 0)) bad = "inv_mass_perkg is not finite and >= 0";
    else if (!rowFinite(inv_inertia, i)) bad = "inv_inertia_body_perkgm2 is not finite";
    else if (material(i) >= w.ice_materials.size()) bad = "material is no index into World::ice_materials";
    if (bad) fail(stage, floeName(id(i), i) + ": " + bad);
  }
}

void checkBodies(const World& w, const char* stage) {
  for (std::size_t b = 0; b < w.bodies.size(); ++b) {
    const RigidBody& r = w.bodies[b];
    const char* bad = nullptr;
    if (!r.position_m.allFinite()) bad = "position_m is not finite";
    else if (!r.orientation.coeffs().allFinite()) bad = "orientation is not finite";
    else if (!r.velocity_mps.allFinite()) bad = "velocity_mps is not finite";
    else if (!r.angular_velocity_radps.allFinite()) bad = "angular_velocity_radps is not finite";
    else if (!(std::isfinite(r.mass_kg) && r.mass_kg >= 0)) bad = "mass_kg is not finite and >= 0";
    else if (!(std::isfinite(r.inv_mass_perkg) && r.inv_mass_perkg >= 0)) bad = "inv_mass_perkg is not finite and >= 0";
    if (bad) fail(stage, "rigid body " + std::to_string(b) + ": " + bad);
  }
  for (std::size_t s = 0; s < w.level_ice.size(); ++s) {
    const LevelIce& sheet = w.level_ice[s];
    if (sheet.body >= w.bodies.size()) fail(stage, "level ice " + std::to_string(s) + ": body is no index into bodies");
    for (std::size_t k = 0; k < sheet.convex_pieces_m.size(); ++k) {
      const std::string why = pieceProblem(sheet.convex_pieces_m[k]);
      if (!why.empty()) fail(stage, "level ice " + std::to_string(s) + ": convex piece " + std::to_string(k) + " " + why);
    }
  }
}

}  // namespace

void validateWorld(const World& world, const char* after_stage) {
  const char* stage = after_stage ? after_stage : "(none)";
  checkFloeOffsets(world.floes, stage);   // first: the checks below index through the offsets
  checkFloeIds(world.floes, stage);
  checkFloeShapes(world.floes, stage);
  checkFloeState(world, stage);
  checkBodies(world, stage);
}

}  // namespace icetank
