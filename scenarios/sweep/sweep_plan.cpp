// Sweep expansion and validation (sweep_plan.hpp).
#include "scenarios/sweep/sweep_plan.hpp"

#include "kernels/types/input_error.hpp"
#include "kernels/random.hpp"
#include "scenarios/scene/builtin.hpp"

#include <cmath>
#include <cstdio>

namespace icetank {

namespace {

constexpr std::int64_t kMaxRuns = 1000000;

// cos and sin of an angle in degrees, exact at multiples of 90 degrees (so 90 deg writes x = 0, not 6e-17).
void directionComponents(double angle_deg, double* c, double* s) {
  const double turns = angle_deg / 90.0;
  if (turns == std::floor(turns)) {
    const long q = ((static_cast<long>(std::fmod(turns, 4.0)) % 4) + 4) % 4;
    const double cs[4] = {1, 0, -1, 0}, sn[4] = {0, 1, 0, -1};
    *c = cs[q];
    *s = sn[q];
    return;
  }
  const double a = angle_deg * (M_PI / 180.0);
  *c = std::cos(a);
  *s = std::sin(a);
}

const SweepValue* freeValue(const SweepDescription& d, const SweepRun& run, const std::string& name) {
  for (std::size_t p = 0; p < d.parameters.size(); ++p)
    if (d.parameters[p].name == name) return &d.parameters[p].values[run.value_index[p]];
  return nullptr;
}

// Fills run.overrides from its value indices, parameter by parameter, then the seed.
void buildOverrides(const SweepDescription& d, SweepRun& run) {
  run.overrides.clear();
  for (std::size_t p = 0; p < d.parameters.size(); ++p) {
    const SweepParameter& par = d.parameters[p];
    const SweepValue& v = par.values[run.value_index[p]];
    if (par.kind == SweepParameter::Kind::Path) {
      run.overrides.emplace_back(par.path, v.text);
    } else if (par.kind == SweepParameter::Kind::Direction) {
      const double speed = par.speed_parameter.empty() ? par.speed_mps : freeValue(d, run, par.speed_parameter)->number;
      double c = 0, s = 0;
      directionComponents(v.number, &c, &s);
      for (const auto& t : par.targets) {
        run.overrides.emplace_back(t + "@x", formatSweepNumber(speed * c));
        run.overrides.emplace_back(t + "@y", formatSweepNumber(speed * s));
      }
    }
  }
  run.seed_overridden = d.seed_rule != SweepDescription::SeedRule::Scenario;
  if (run.seed_overridden) {
    run.seed = sweepRunSeed(d.seed_rule, d.seed_base, run.index);
    for (const auto& path : d.seed_paths) run.overrides.emplace_back(path, std::to_string(run.seed));
  }
}

Scenario loadWith(const SweepDescription& d, const std::vector<ScenarioOverride>& overrides) {
  if (d.base_builtin) {
    const BuiltinScenario* b = findBuiltinScenario(d.base_path);
    return readScenarioText(b->xml, "builtin:" + d.base_path, ".", overrides);
  }
  return readScenarioFile(d.base_path, overrides);
}

}  // namespace

std::uint64_t sweepRunSeed(SweepDescription::SeedRule rule, std::uint64_t base, std::int64_t index) {
  switch (rule) {
    case SweepDescription::SeedRule::Fixed: return base;
    case SweepDescription::SeedRule::BasePlusIndex: return base + static_cast<std::uint64_t>(index);
    case SweepDescription::SeedRule::PerRun:
      return mix64(mix64(base) ^ (static_cast<std::uint64_t>(index) + 0x9e3779b97f4a7c15ULL)) >> 11;
    case SweepDescription::SeedRule::Scenario: break;
  }
  return 0;
}

std::string sweepRunFolderName(std::int64_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run_%04lld", static_cast<long long>(index));
  return buf;
}

SweepPlan expandSweep(const SweepDescription& d) {
  SweepPlan plan;
  plan.description = d;
  const std::size_t P = d.parameters.size();
  std::int64_t R = 1;
  if (d.combine == SweepDescription::Combine::Zip) {
    R = static_cast<std::int64_t>(d.parameters.front().values.size());
  } else {
    for (const auto& p : d.parameters) {
      R *= static_cast<std::int64_t>(p.values.size());
      if (R > kMaxRuns) throw InputError(d.file, "/sweep", "the grid has more than " + std::to_string(kMaxRuns) + " runs");
    }
  }
  plan.runs.resize(static_cast<std::size_t>(R));
  for (std::int64_t i = 0; i < R; ++i) {
    SweepRun& run = plan.runs[static_cast<std::size_t>(i)];
    run.index = i;
    run.value_index.assign(P, 0);
    if (d.combine == SweepDescription::Combine::Zip) {
      for (std::size_t p = 0; p < P; ++p) run.value_index[p] = static_cast<std::size_t>(i);
    } else {
      std::int64_t rest = i;   // mixed-radix digits, the last parameter fastest
      for (std::size_t p = P; p-- > 0;) {
        const auto n = static_cast<std::int64_t>(d.parameters[p].values.size());
        run.value_index[p] = static_cast<std::size_t>(rest % n);
        rest /= n;
      }
    }
    buildOverrides(d, run);
  }
  return plan;
}

Scenario loadSweepRunScenario(const SweepDescription& d, const SweepRun& run) { return loadWith(d, run.overrides); }

std::vector<std::string> validateSweepPlan(const SweepPlan& plan) {
  const SweepDescription& d = plan.description;
  // The base itself must read.
  try {
    (void)loadWith(d, {});
  } catch (const InputError& e) {
    throw InputError(d.file, "/sweep/base", std::string("the base scenario is rejected: ") + e.what());
  }
  // Each path parameter on its own, value by value: if every value is rejected, the path or the kind of the
  // list is wrong (a description error); if only some are, those runs are rejected below.
  for (const auto& p : d.parameters) {
    if (p.kind == SweepParameter::Kind::Free) continue;
    std::string first_error;
    std::size_t rejected = 0;
    for (const auto& v : p.values) {
      std::vector<ScenarioOverride> o;
      if (p.kind == SweepParameter::Kind::Path) {
        o.emplace_back(p.path, v.text);
      } else {
        for (const auto& t : p.targets) {
          o.emplace_back(t + "@x", "0");
          o.emplace_back(t + "@y", "0");
        }
      }
      try {
        (void)loadWith(d, o);
      } catch (const InputError& e) {
        if (first_error.empty()) first_error = e.what();
        ++rejected;
      }
      if (p.kind == SweepParameter::Kind::Direction) break;   // the targets do not depend on the angle
    }
    const std::size_t tried = p.kind == SweepParameter::Kind::Direction ? 1 : p.values.size();
    if (rejected == tried)
      throw InputError(d.file, p.element,
                       "'" + (p.kind == SweepParameter::Kind::Path ? p.path : p.targets.front()) +
                           "' does not fit the base scenario (every value is rejected): " + first_error);
  }
  for (const auto& path : d.seed_paths) {
    if (d.seed_rule == SweepDescription::SeedRule::Scenario) break;
    try {
      (void)loadWith(d, {{path, "1"}});
    } catch (const InputError& e) {
      throw InputError(d.file, "/sweep/seed@paths", "'" + path + "' does not take a seed: " + e.what());
    }
  }
  std::vector<std::string> rejected(plan.runs.size());
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    try {
      (void)loadWith(d, plan.runs[i].overrides);
    } catch (const InputError& e) {
      rejected[i] = std::string("rejected before start: ") + e.what();
    }
  }
  return rejected;
}

}  // namespace icetank
