// generateIceField: validation, dispatch on the field kind, per-floe properties, statistics
// (Metrikin 2014, Sec. 4.3 and 4.3.2: the field is made in 2D, then each floe is extruded to its thickness,
// set at its floating equilibrium, and the achieved concentration and generation time are reported).
#include "scenarios/icefield/ice_field.hpp"

#include "io/floe_file.hpp"
#include "scenarios/icefield/floe_list_validation.hpp"
#include "kernels/parallel.hpp"
#include "scenarios/icefield/generators.hpp"
#include "scenarios/icefield/property_distributions.hpp"

#include <chrono>

namespace icetank {

namespace {

// FloeSpecs from bare outlines: properties from each floe's own stream, equilibrium height, flags.
std::vector<FloeSpec> makeFloes(const icefield::FlatPolygons& polygons, const IceFieldSpec& spec,
                                const IceProperties& ice, const FluidProperties& fluid) {
  const Index n = polygons.size();
  std::vector<FloeSpec> floes(static_cast<std::size_t>(n));
  const double rho_ratio = ice.density_kgpm3 / fluid.density_kgpm3;
  parallelFor("icetank::icefield::make_floes", n, [&](Index i) {
    FloeSpec& f = floes[static_cast<std::size_t>(i)];
    f.outline_world_m.assign(polygons.data(i), polygons.data(i) + polygons.count(i));
    const icefield::FloeProperties p = icefield::drawFloeProperties(ice, spec.seed, static_cast<std::uint64_t>(i));
    f.thickness_m = p.thickness_m;
    f.sigma_f_Pa = p.sigma_f_Pa;
    f.sigma_c_Pa = p.sigma_c_Pa;
    f.density_kgpm3 = ice.density_kgpm3;
    // Draft h rho_i / rho_w (Sec. 4.3): the prism centre sits at h / 2 - draft.
    f.center_z_m = p.thickness_m * (0.5 - rho_ratio);
    f.velocity_mps = fluid.ice_initial_velocity_mps;
    const double area_m2 = icefield::signedAreaOf(polygons.data(i), polygons.count(i));
    // Sec. 5.2: only floes larger than L_breakable h^2 may crush and fracture.
    if (ice.breakable && area_m2 > ice.breakable_length_ratio * p.thickness_m * p.thickness_m)
      f.flags |= kFloeBreakable;
  });
  return floes;
}

std::vector<FloeSpec> readFileField(const IceFieldSpec& spec, const IceProperties& ice,
                                    const FluidProperties& fluid, const TankSpec& tank,
                                    std::vector<std::uint32_t>& lines) {
  FloeFileDefaults defaults;
  defaults.thickness_m = ice.thickness_m.value;
  defaults.density_kgpm3 = ice.density_kgpm3;
  defaults.sigma_f_Pa = ice.flexural_strength_Pa.value;
  defaults.sigma_c_Pa = ice.compressive_strength_Pa.value;
  defaults.water_density_kgpm3 = fluid.density_kgpm3;
  defaults.breakable_length_ratio = ice.breakable ? ice.breakable_length_ratio : 0.0;
  // The scenario reader has already resolved the path against the scenario's folder (docs/scenario.md).
  std::vector<FloeSpec> floes = readFloeFile(spec.floe_file_path, defaults, &lines);
  // A listed floe gets the checks the generators guarantee by construction (floe_list_validation.hpp).
  icefield::validateListedFloes(floes, {spec.floe_file_path, lines}, tank, fluid.density_kgpm3);
  for (FloeSpec& f : floes)
    if (f.velocity_mps.isZero()) f.velocity_mps = fluid.ice_initial_velocity_mps;
  return floes;
}

}  // namespace

IceFieldResult generateIceField(const IceFieldSpec& spec, const IceProperties& ice, const FluidProperties& fluid,
                                const TankSpec& tank, const std::string& source_file) {
  const auto start = std::chrono::steady_clock::now();
  validateIceField(spec, ice, fluid, tank, source_file);
  IceFieldResult result;
  icefield::GeneratedField generated;
  bool broken = true;
  switch (spec.kind) {
    case IceFieldSpec::Kind::None: broken = false; break;
    case IceFieldSpec::Kind::Level:
      result.level_ice = icefield::generateLevelIce(spec, ice, fluid);
      broken = false;
      break;
    case IceFieldSpec::Kind::Random: generated = icefield::generateRandomField(spec); break;
    case IceFieldSpec::Kind::Grid: generated = icefield::generateGridField(spec); break;
    case IceFieldSpec::Kind::SizeDistributed: generated = icefield::generateSizeDistributedField(spec); break;
    case IceFieldSpec::Kind::Dense: generated = icefield::generateDenseField(spec); break;
    case IceFieldSpec::Kind::File:
      result.floes = readFileField(spec, ice, fluid, tank, result.floe_file_lines);
      broken = false;
      break;
  }
  if (broken) {
    result.floes = makeFloes(generated.polygons, spec, ice, fluid);
    result.nominal_size_m = std::move(generated.nominal_size_m);
  }
  const double region_m2 = (spec.x_max_m - spec.x_min_m) * (spec.y_max_m - spec.y_min_m);
  const double target = spec.kind == IceFieldSpec::Kind::Level ? 1.0 : spec.concentration;
  result.stats = computeIceFieldStats(result.floes, result.level_ice, region_m2, target);
  if (broken) result.stats.target_reached = generated.target_reached;
  result.stats.notes = std::move(generated.notes);
  result.stats.generation_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace icetank
