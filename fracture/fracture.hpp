#pragma once
// Ice fracture, the stage after the solve (Metrikin 2014 Sec. 5.5; docs/architecture.md "One time step"):
// every crushing patch with a load is tested in parallel (radial crack, then splitting, then bending), the
// results are collected in a fixed order into one FloeBatch, level-ice updates and FractureEvents, and
// applyFractures changes the world in one compaction pass. Same history at any thread count: each candidate
// writes only its own slot, random draws are counter-based (seed, step, floe id), collection is serial.
#include "fracture/thresholds.hpp"
#include "kernels/types/step_record.hpp"
#include "kernels/world/world.hpp"
#include "solver/crushing_patches.hpp"

#include <cstdint>
#include <vector>

namespace icetank {

struct IceProperties;

// Parameters of the fracture model (from the scenario's <ice> element).
struct FractureSettings {
  bool enabled = true;                  // IceProperties::breakable
  double breakable_length_ratio = 20;   // L_breakable: a child is breakable when area > L h^2 (Sec. 5.2)
  double split_length_factor = 2.0;     // S_k: splitting when R_bending < length < S_k R_bending (Sec. 5.5.2)
  double narrowness_ratio = 5.0;        // R_size: largest OBB side ratio of a split half (Alg. 9)
  FractureThresholds thresholds = scaledThresholds(1.0);   // flake area, cleaning edge, guards (scaled)
  int min_wedges = 3, max_wedges = 5;   // N_wedges uniform in [min, max] (Sec. 5.5.1)
};

// Checks the scenario's ice properties and builds the settings; InputError names the element when a value is
// out of range (S_k >= 1, R_size >= 1, L_breakable > 0, geometric_scale > 0).
FractureSettings fractureSettingsFrom(const IceProperties& ice);

// The new outline of a level-ice sheet that lost pieces (world xy, CCW) and its convex decomposition.
struct LevelIceUpdate {
  std::int32_t level_ice = -1;          // index into World::level_ice
  Polygon2 outline_m;
  std::vector<Polygon2> convex_pieces_m;
};

// Book-keeping of one event: which appended floes are its children, and its areas [m^2]:
// parent = children + discarded (+ remaining, the part that stays level ice).
struct FractureRecord {
  std::int64_t first_child = 0;         // index into FractureResult::batch.append
  std::int32_t child_count = 0;
  std::int64_t patch = -1;              // index of the patch that triggered it
  double parent_area_m2 = 0;            // floe or level-ice sheet before the fracture
  double children_area_m2 = 0;          // floes appended
  double discarded_area_m2 = 0;         // flakes deleted and cleaning trims
  double remaining_area_m2 = 0;         // level ice left (0 for floes)
  double edge_stress_Pa = 0;            // sigma_yy that nucleated the radial crack
  double wedge_stress_Pa = 0;           // sigma_max of the wedge beam
  double bending_radius_m = 0;          // R_bending
  int n_wedges = 0;
};

// Everything one step's fracture changes, in a fixed order (floes by stable id, then level-ice sheets by
// index; one fracture per floe or sheet per step, from its first patch in patch order that breaks it).
struct FractureResult {
  FloeBatch batch;                              // parents removed, children appended in event order
  std::vector<FractureEvent> events;            // children_ids filled by applyFractures
  std::vector<FractureRecord> records;          // one per event
  std::vector<LevelIceUpdate> level_ice_updates;
  bool empty() const { return events.empty(); }
};

// Tests every patch of `patches` that carries a load (force_N filled after the solve) against the current
// world. dt_s: time since the patches were built; the floes have moved by one integration step since, so the
// load point is carried with its floe (pass 0 when fracture runs before integration). seed and step key the
// N_wedges draws (RandomStream::Wedges, key = floe id, or 2^63 + sheet index for level ice).
FractureResult computeFractures(const World& world, const CrushingPatches& patches, const FractureSettings& settings,
                                double dt_s, std::uint64_t seed, std::int64_t step);

// Applies the batch (FloeBuffers::applyBatch: one compaction pass, children get consecutive ids from
// nextId()), replaces the outlines of level-ice sheets that lost pieces, and fills the events' children_ids.
void applyFractures(World& world, FractureResult& result);

}  // namespace icetank
