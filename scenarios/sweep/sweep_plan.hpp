#pragma once
// Expansion of a sweep description into runs (docs/sweep.md): run i's parameter values, the scenario overrides
// they mean and its seed, in a deterministic order (grid: the first parameter varies slowest, like nested
// loops in document order; zip: value k of every parameter together). And the check before any run starts:
// every path is tried against the scenario reader value by value, so an unknown path or a value of the wrong
// kind stops the sweep with an InputError; a value only some runs get that the reader rejects (a negative
// thickness) marks just those runs as rejected, and they are reported as failed without being started.
#include "kernels/types/scenario.hpp"
#include "io/scenario_reader.hpp"
#include "scenarios/sweep/sweep_description.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace icetank {

struct SweepRun {
  std::int64_t index = 0;                   // 0..R-1
  std::vector<std::size_t> value_index;     // per parameter: index into SweepParameter::values
  std::vector<ScenarioOverride> overrides;  // what the run changes in the base scenario, in parameter order
  bool seed_overridden = false;             // false: the scenario's own seed (SeedRule::Scenario)
  std::uint64_t seed = 0;                   // the seed written when seed_overridden
};

struct SweepPlan {
  SweepDescription description;
  std::vector<SweepRun> runs;
};

// Expands the runs. Throws InputError when the sweep has more than 1e6 runs.
SweepPlan expandSweep(const SweepDescription& description);

// The seed of run `index` under `rule` (PerRun: a 64-bit mix of base and index, below 2^53 so it is exact
// as a double in the summary).
std::uint64_t sweepRunSeed(SweepDescription::SeedRule rule, std::uint64_t base, std::int64_t index);

// The base scenario with run `run`'s overrides. Throws InputError (the scenario reader's message).
Scenario loadSweepRunScenario(const SweepDescription& description, const SweepRun& run);

// Checks the plan before any run starts. Throws InputError naming the sweep file and parameter when a path
// is unknown or a value list does not fit its element (every value of the parameter is rejected on its own).
// Returns per run "" (runnable) or the reason it was rejected.
std::vector<std::string> validateSweepPlan(const SweepPlan& plan);

// "run_0007": the folder of run `index` below the sweep's output folder.
std::string sweepRunFolderName(std::int64_t index);

}  // namespace icetank
