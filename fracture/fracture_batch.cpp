// computeFractures / applyFractures: the deferred, parallel fracture batch (see fracture/fracture.hpp).
#include "fracture/fracture.hpp"

#include "fracture/bending.hpp"
#include "fracture/detail/cgal_polygons.hpp"
#include "fracture/initiation.hpp"
#include "fracture/new_floes.hpp"
#include "fracture/splitting.hpp"
#include "kernels/types/input_error.hpp"
#include "kernels/types/scenario.hpp"
#include "kernels/buffer.hpp"
#include "kernels/parallel.hpp"
#include "kernels/random.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace icetank {

namespace {

constexpr std::uint64_t kLevelIceKeyBit = 1ull << 63;

// What one patch would do to its ice, computed from the unchanged world (one slot per patch).
struct Candidate {
  bool fractured = false;
  bool level_ice = false;
  std::uint64_t key = 0;             // floe stable id, or sheet index for level ice
  std::int64_t floe_index = -1;
  std::int32_t sheet = -1;
  FractureEvent::Mode mode = FractureEvent::Mode::Splitting;
  double load_N = 0;
  std::vector<FloeSpec> children;
  LevelIceUpdate update;
  FractureRecord record;
};

// The polygon to keep as the level-ice sheet: the largest of `from` (lowest index on ties).
std::size_t largestIndex(const std::vector<Polygon2>& from) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < from.size(); ++i)
    if (std::abs(signedArea(from[i])) > std::abs(signedArea(from[best]))) best = i;
  return best;
}

Candidate evaluate(const World& world, const CrushingPatch& patch, std::int64_t patch_index,
                   const FractureSettings& settings, double dt_s, std::uint64_t seed, std::int64_t step) {
  Candidate c;
  const FloeBuffers& floes = world.floes;
  const bool is_sheet = patch.level_ice >= 0;
  if (is_sheet && patch.level_ice >= static_cast<std::int32_t>(world.level_ice.size())) return c;
  if (!is_sheet && (patch.floe_index < 0 || patch.floe_index >= floes.size())) return c;
  if (!is_sheet && (!patch.may_fracture || (floes.flags(patch.floe_index) & kFloeBreakable) == 0)) return c;

  // Ice polygon, plate and parent state.
  Polygon2 outline;
  ParentState parent;
  PatchLoad load;
  load.force_N = patch.force_N;
  load.area_m2 = patch.area_m2;
  load.normal = patch.normal;
  load.load_point_m = patch.load_point_m.head<2>();
  if (is_sheet) {
    const LevelIce& sheet = world.level_ice[static_cast<std::size_t>(patch.level_ice)];
    outline = sheet.outline_m;
    parent.thickness_m = sheet.thickness_m;
    parent.sigma_f_Pa = sheet.sigma_f_Pa;
    parent.sigma_c_Pa = sheet.sigma_c_Pa;
    parent.material = sheet.material;
    parent.flags = kFloeFromLevelIce;
    parent.center_of_mass_m = Eigen::Vector3d(0, 0, sheet.top_z_m - 0.5 * sheet.thickness_m);
    c.key = static_cast<std::uint64_t>(patch.level_ice);
  } else {
    const std::int64_t i = patch.floe_index;
    outline = floes.outlineWorld(i);
    parent.id = floes.id(i);
    parent.generation = floes.generation(i);
    parent.flags = floes.flags(i);
    parent.thickness_m = floes.thickness_m(i);
    parent.sigma_f_Pa = floes.sigma_f_Pa(i);
    parent.sigma_c_Pa = floes.sigma_c_Pa(i);
    parent.material = floes.material(i);
    parent.center_of_mass_m = load3(floes.position_m, i);
    parent.velocity_mps = load3(floes.velocity_mps, i);
    parent.angular_velocity_radps = load3(floes.angular_velocity_radps, i);
    parent.density_kgpm3 = floes.mass_kg(i) / (floes.area_m2(i) * floes.thickness_m(i));
    // The patch was built before this step's integration moved the floe by dt: carry its load point along
    // (first order in dt; the hull normal turns by Omega dt, which is negligible).
    const Eigen::Vector3d p = patch.load_point_m;
    const Eigen::Vector3d c_before = parent.center_of_mass_m - parent.velocity_mps * dt_s;
    const Eigen::Vector3d moved = p + (parent.velocity_mps + parent.angular_velocity_radps.cross(p - c_before)) * dt_s;
    load.load_point_m = moved.head<2>();
    c.key = parent.id;
  }
  // A material index past the table (or an empty table) falls back to the defaults rather than crashing.
  const IceMaterial material = parent.material < world.ice_materials.size() ? world.ice_materials[parent.material]
                                                                              : IceMaterial{};
  if (is_sheet) parent.density_kgpm3 = material.density_kgpm3;
  const PlateProperties plate = plateProperties(parent.thickness_m, material.youngs_modulus_Pa, material.poisson_ratio,
                                                world.env.water_density_kgpm3, world.env.gravity_mps2.norm());

  // Sec. 5.5.1: radial crack; N_wedges from the counter-based stream, so any thread draws the same number.
  CounterRng rng(seed, RandomStream::Wedges, static_cast<std::uint64_t>(step), is_sheet ? kLevelIceKeyBit | c.key : c.key);
  const int n_wedges = rng.integer(settings.min_wedges, settings.max_wedges);
  const FractureThresholds& t = settings.thresholds;
  const CrackInitiation ci = initiateCrack(outline, load, plate, parent.sigma_f_Pa, n_wedges, t.crack_inset_m);
  if (!ci.radial_crack) return c;

  // Sec. 5.5.2 splitting first; Sec. 5.5.3 bending when splitting is not performed.
  std::vector<Polygon2> stays;      // candidates for the remaining level-ice sheet
  std::vector<Polygon2> breaks;     // pieces that become floes
  const SplitResult split = trySplit(outline, ci, settings.split_length_factor, settings.narrowness_ratio, t);
  if (split.outcome == SplitOutcome::Split) {
    c.mode = FractureEvent::Mode::Splitting;
    (is_sheet ? stays : breaks) = {split.pieces[0], split.pieces[1]};
  } else if (ci.wedge_stress_Pa >= parent.sigma_f_Pa) {
    const BendingPieces bent = bendPolygon(outline, ci.crack_start_m, ci.crack_angle_rad, ci.n_wedges, ci.bending_radius_m);
    if (!bent.ok) return c;
    c.mode = FractureEvent::Mode::Bending;
    if (is_sheet) stays = bent.remnants; else breaks = bent.remnants;
    breaks.insert(breaks.end(), bent.wedges.begin(), bent.wedges.end());
  } else {
    return c;
  }

  c.record.parent_area_m2 = std::abs(signedArea(outline));
  if (is_sheet) {
    if (stays.empty()) { stays = breaks; breaks.clear(); }
    const std::size_t keep = largestIndex(stays);
    Polygon2 sheet_outline = stays[keep];
    if (signedArea(sheet_outline) < 0) std::reverse(sheet_outline.begin(), sheet_outline.end());
    for (std::size_t i = 0; i < stays.size(); ++i)
      if (i != keep) breaks.push_back(stays[i]);
    c.update.level_ice = patch.level_ice;
    c.update.convex_pieces_m = fracture_detail::convexPartition(sheet_outline);
    if (c.update.convex_pieces_m.empty()) return c;   // no collision shape for the sheet: do not break
    c.record.remaining_area_m2 = std::abs(signedArea(sheet_outline));
    c.update.outline_m = std::move(sheet_outline);
  }
  const FinishedPieces finished = finishPieces(breaks, t);
  for (std::size_t k = 0; k < finished.polygons.size(); ++k)
    c.children.push_back(childFloeSpec(finished.polygons[k], finished.convex_pieces[k], parent,
                                       settings.breakable_length_ratio));
  if (!is_sheet && c.children.empty()) c.mode = FractureEvent::Mode::Crushing;   // all of it crushed to flakes
  c.record.children_area_m2 = finished.kept_area_m2;
  c.record.discarded_area_m2 = finished.discarded_area_m2;
  c.record.patch = patch_index;
  c.record.edge_stress_Pa = ci.edge_stress_Pa;
  c.record.wedge_stress_Pa = ci.wedge_stress_Pa;
  c.record.bending_radius_m = ci.bending_radius_m;
  c.record.n_wedges = ci.n_wedges;
  c.fractured = true;
  c.level_ice = is_sheet;
  c.floe_index = patch.floe_index;
  c.sheet = patch.level_ice;
  c.load_N = patch.force_N.norm();
  return c;
}

void requireAtLeast(double value, double lo, bool strict, const char* element, const char* what) {
  if (std::isfinite(value) && (strict ? value > lo : value >= lo)) return;
  throw InputError("", std::string("/scenario/scene/ice/") + element,
                   std::string(what) + " (got " + std::to_string(value) + ")");
}

}  // namespace

FractureSettings fractureSettingsFrom(const IceProperties& ice) {
  requireAtLeast(ice.split_length_factor, 1.0, false, "split_length_factor",
                 "S_k must be a number >= 1: splitting needs R_bending < length < S_k R_bending");
  requireAtLeast(ice.narrowness_ratio, 1.0, false, "narrowness_ratio",
                 "R_size must be a number >= 1 (largest side ratio of a split floe's bounding box)");
  requireAtLeast(ice.breakable_length_ratio, 0.0, true, "breakable_length_ratio",
                 "L_breakable must be a positive number (a floe is breakable when area > L h^2)");
  requireAtLeast(ice.geometric_scale, 0.0, true, "geometric_scale",
                 "the geometric scale must be a positive number (1 = the paper's model-scale thresholds)");
  FractureSettings s;
  s.enabled = ice.breakable;
  s.breakable_length_ratio = ice.breakable_length_ratio;
  s.split_length_factor = ice.split_length_factor;
  s.narrowness_ratio = ice.narrowness_ratio;
  s.thresholds = scaledThresholds(ice.geometric_scale);
  return s;
}

FractureResult computeFractures(const World& world, const CrushingPatches& patches, const FractureSettings& settings,
                                double dt_s, std::uint64_t seed, std::int64_t step) {
  FractureResult result;
  if (!settings.enabled || patches.patches.empty()) return result;
  const std::int64_t n = static_cast<std::int64_t>(patches.patches.size());
  // 1. Every candidate in parallel, each into its own slot (heavy items: exact Booleans).
  std::vector<Candidate> slots(static_cast<std::size_t>(n));
  parallelForCoarse("icetank::fracture::candidates", n, [&](Index i) {
    slots[static_cast<std::size_t>(i)] =
        evaluate(world, patches.patches[static_cast<std::size_t>(i)], i, settings, dt_s, seed, step);
  });
  // 2. Fixed order: floes by stable id, then sheets by index; within one ice body, patch order.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (slots[i].fractured) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Candidate& x = slots[a];
    const Candidate& y = slots[b];
    if (x.level_ice != y.level_ice) return !x.level_ice;
    return x.key < y.key;
  });
  // 3. One fracture per ice body and step: its first breaking patch.
  for (std::size_t k = 0; k < order.size(); ++k) {
    Candidate& c = slots[order[k]];
    if (k > 0) {
      const Candidate& prev = slots[order[k - 1]];
      if (prev.level_ice == c.level_ice && prev.key == c.key) continue;
    }
    FractureEvent e;
    e.time_s = world.time_s;
    e.parent_id = c.level_ice ? kNoParent : c.key;
    e.level_ice = c.level_ice ? c.sheet : -1;
    e.mode = c.mode;
    e.load_N = c.load_N;
    c.record.first_child = static_cast<std::int64_t>(result.batch.append.size());
    c.record.child_count = static_cast<std::int32_t>(c.children.size());
    for (FloeSpec& s : c.children) result.batch.append.push_back(std::move(s));
    if (c.level_ice) result.level_ice_updates.push_back(std::move(c.update));
    else result.batch.remove_indices.push_back(c.floe_index);
    result.events.push_back(std::move(e));
    result.records.push_back(c.record);
  }
  return result;
}

void applyFractures(World& world, FractureResult& result) {
  if (result.empty()) return;
  const FloeId first_id = world.floes.nextId();
  world.floes.applyBatch(result.batch, world.time_s);
  for (std::size_t e = 0; e < result.events.size(); ++e) {
    const FractureRecord& r = result.records[e];
    std::vector<std::uint64_t>& ids = result.events[e].children_ids;
    ids.clear();
    for (std::int32_t k = 0; k < r.child_count; ++k)
      ids.push_back(first_id + static_cast<FloeId>(r.first_child) + static_cast<FloeId>(k));
  }
  for (const LevelIceUpdate& u : result.level_ice_updates) {
    LevelIce& sheet = world.level_ice[static_cast<std::size_t>(u.level_ice)];
    sheet.outline_m = u.outline_m;
    sheet.convex_pieces_m = u.convex_pieces_m;
  }
}

}  // namespace icetank
