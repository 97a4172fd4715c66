#pragma once
// Ice field generation (Metrikin 2014, Sec. 4.3): the public entry point of scenarios/icefield.
//
// generateIceField turns the scenario's <ice_field> (kernels/types/scenario.hpp, IceFieldSpec) into floes and level ice:
//   None            nothing;
//   Level           a level ice sheet over the field rectangle (Sec. 4.3.1), in strips when the thickness
//                   varies along x (level_ice.cpp);
//   Random          the paper's packing algorithm, Sec. 4.3.2, Fig. 14, Alg. 2-3 (random_field.cpp);
//   Grid            regular floes with jitter (grid_field.cpp);
//   SizeDistributed power-law or lognormal sizes placed largest first (size_distributed_field.cpp);
//   Dense           a power diagram shrunk to the target, up to 95 % and more (dense_field.cpp);
//   File            a floe file (io/floe_file.hpp, readFloeFile).
// Floes get per-floe properties from the <ice> distributions, start at their floating equilibrium with the
// fluid's initial ice velocity, and are flagged breakable when area > L_breakable h^2 (Sec. 5.2).
// The result depends only on the inputs and the seed, never on the thread count. docs/icefield.md has the
// definitions, parameters and measured figures.
#include "kernels/types/scenario.hpp"
#include "kernels/world/floes.hpp"
#include "kernels/world/rigid_body.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace icetank {

// What the generation achieved (the paper reports concentration and time, Sec. 4.3.2).
struct IceFieldStats {
  double target_concentration = 0;     // requested, 0..1
  double achieved_concentration = 0;   // ice area / field rectangle area (level ice counts as 1)
  bool target_reached = false;         // the generator met the target (to 0.1 % absolute)
  std::int64_t floe_count = 0;
  std::int64_t level_ice_pieces = 0;   // strips of the level ice sheet
  double ice_area_m2 = 0;              // sum of floe areas (plus level ice)
  double region_area_m2 = 0;           // field rectangle
  double size_min_m = 0, size_mean_m = 0, size_max_m = 0;        // characteristic size sqrt(area)
  double area_min_m2 = 0, area_mean_m2 = 0, area_max_m2 = 0;     // floe areas
  double generation_time_s = 0;        // wall-clock time of generateIceField (reported, never tested)
  std::vector<std::string> notes;      // warnings and corrections of the generator
};

struct IceFieldResult {
  std::vector<FloeSpec> floes;         // world xy outlines, CCW, convex
  std::vector<LevelIce> level_ice;     // `body` is left 0: the scene builder sets it
  IceFieldStats stats;
  // Per generated floe: size in its own frame (paper: length and width of the bounding rectangle, Sec. 4.3.2;
  // sqrt(area) twice for the size-distributed and dense fields) [m]. Empty for level and file fields.
  std::vector<Eigen::Vector2d> nominal_size_m;
  // File fields: per floe its 1-based line in the floe file (for the vessel check of the scene builder).
  std::vector<std::uint32_t> floe_file_lines;
};

// Generates the field. Throws InputError (element paths under /scenario/scene/ice_field, /scenario/scene/ice)
// for parameters no generator can use; `source_file` names the scenario file in the message.
IceFieldResult generateIceField(const IceFieldSpec& spec, const IceProperties& ice, const FluidProperties& fluid,
                                const TankSpec& tank, const std::string& source_file = "");

// Upper bounds of the generator counts: each bounds the work of a generation that cannot reach its target
// (docs/scenario.md, "Input limits"). kMaxPlacementWork bounds their product, the number of candidate
// expansions the random field may try: n_size * n_fails * (n_trials + 1) * (n_expand + 1).
inline constexpr std::int64_t kMaxSizeClasses = 1000;        // n_size
inline constexpr std::int64_t kMaxFailedPlacements = 1000000;  // n_fails
inline constexpr std::int64_t kMaxExpandSteps = 64;          // n_expand: each step halves the size gap
inline constexpr std::int64_t kMaxTrials = 10000;            // n_trials
inline constexpr double kMaxPlacementWork = 2e9;             // ~ 30 min at ~1 us per expansion
// Smallest floe size [m]: below a millimetre floes are no longer rigid bodies of an ice tank.
inline constexpr double kMinFloeSize_m = 1e-3;

// Checks the spec and properties against what the selected generator needs (field_validation.cpp).
void validateIceField(const IceFieldSpec& spec, const IceProperties& ice, const FluidProperties& fluid,
                      const TankSpec& tank, const std::string& source_file = "");

// Statistics of a set of floes in a field rectangle of area region_area_m2 (field_stats.cpp).
IceFieldStats computeIceFieldStats(const std::vector<FloeSpec>& floes, const std::vector<LevelIce>& level_ice,
                                   double region_area_m2, double target_concentration);

// The statistics as text, like the paper's report: concentration, count, sizes, time, notes.
std::string formatIceFieldStats(const IceFieldStats& stats);

// Top view of the field as SVG text (like Fig. 15): tank outline, field rectangle, level ice and floes filled
// (field_svg.cpp). North up: world y points up in the picture.
std::string iceFieldSvg(const IceFieldResult& field, const IceFieldSpec& spec, const TankSpec& tank);

// Writes iceFieldSvg to `path`; throws InputError if the file cannot be written.
void writeIceFieldSvg(const std::string& path, const IceFieldResult& field, const IceFieldSpec& spec,
                      const TankSpec& tank);

// Name of a field kind as the scenario writes it ("random", "dense", ...).
const char* iceFieldKindName(IceFieldSpec::Kind kind);

}  // namespace icetank
