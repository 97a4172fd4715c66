#pragma once
// Checkpoint and restart of a Simulation (docs/output.md "Checkpoints"). What a checkpoint holds, in order:
//   world          floes (every column, outlines, pieces, next id), rigid-body poses, velocities and loads,
//                  level-ice outlines, time, step, current            (kernels/world/world_state.hpp)
//   contact_cache  warm-start impulses                                 (collision/contact_cache.hpp)
//   narrow_phase   separating-axis cache                               (collision/narrow_phase.hpp)
//   solver         persistent graph colours                            (solver/graph_colouring.hpp)
//   joints         accumulated impulses and last reactions of the carriage joint
//   controller     the DP controller's reference filter and integrators (or none)
//   simulation     steps total, towed distance, counters, stage times, the thrust command, the loads the
//                  controller measures at the next step, the output folder
//   result_writer  how far the CSV, the HDF5 series, events and snapshots are written (io/result_writer.hpp)
// Random numbers need no state: every draw is a hash of (seed, step, ...), so the step number restores them.
// What is derived from the scenario (meshes, mass properties, the hull slicer, the mooring's rest lengths)
// is rebuilt from it; the scenario fingerprint makes sure it is the same scenario.
#include "io/checkpoint_file.hpp"
#include "kernels/types/scenario.hpp"
#include "kernels/world/world.hpp"

#include <cstdint>
#include <string>

namespace icetank {

// The scenario a checkpoint was written for, read again from the XML text it stores (overrides included),
// with relative mesh and floe paths resolved as in the original run. Throws InputError.
Scenario checkpointScenario(const Checkpoint& checkpoint, const std::string& checkpoint_path);

// FNV-1a of the scenario text and of the World it builds before the first step (floe outlines, poses and
// thicknesses, body masses, inertias and meshes): a restart refuses a checkpoint whose fingerprint differs,
// which catches an edited scenario, a changed mesh or floe file, and a sweep run of other parameters.
std::uint64_t sceneFingerprint(const Scenario& scenario, const World& initial_world);

// The folder relative input paths of `scenario` are resolved against (absolute; "." for built-ins).
std::string scenarioBaseDirectory(const Scenario& scenario);

}  // namespace icetank
