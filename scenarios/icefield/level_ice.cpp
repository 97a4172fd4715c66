// Level ice (Metrikin 2014, Sec. 4.3.1): "a rectangular region extruded along the Z axis and uniformly
// filled with the ice material of thickness h", a static body that breaks (Sec. 5.5.4). The paper's sheet
// has one thickness; with level_thickness_slope s != 0 the thickness varies along x as
// h(x) = h0 (1 + s (x - x_min)), and since a LevelIce has one thickness the sheet is cut into strips across
// x, each with the thickness at its middle, so that neighbouring strips differ by at most 5 % of h0
// (docs/icefield.md, "Level ice").
#include "scenarios/icefield/generators.hpp"

#include <algorithm>
#include <cmath>

namespace icetank::icefield {

namespace {
constexpr double kMaxRelativeStep = 0.05;   // thickness step between strips, relative to h0
constexpr int kMaxStrips = 256;
}  // namespace

std::vector<LevelIce> generateLevelIce(const IceFieldSpec& spec, const IceProperties& ice,
                                       const FluidProperties& fluid) {
  const Aabb2 region = fieldRegion(spec);
  const double h0 = ice.thickness_m.value;   // the mean (normal, uniform) or median (lognormal) of <thickness_m>
  const double relative_change = std::abs(spec.level_thickness_slope) * region.width();
  const int strips = std::clamp(static_cast<int>(std::ceil(relative_change / kMaxRelativeStep - 1e-12)), 1, kMaxStrips);
  std::vector<LevelIce> sheets(static_cast<std::size_t>(strips));
  for (int k = 0; k < strips; ++k) {
    const double x0 = region.x_min + region.width() * k / strips;
    const double x1 = k + 1 == strips ? region.x_max : region.x_min + region.width() * (k + 1) / strips;
    LevelIce& sheet = sheets[static_cast<std::size_t>(k)];
    sheet.outline_m = {{x0, region.y_min}, {x1, region.y_min}, {x1, region.y_max}, {x0, region.y_max}};
    sheet.convex_pieces_m = {sheet.outline_m};
    sheet.thickness_m = h0 * (1 + spec.level_thickness_slope * (0.5 * (x0 + x1) - region.x_min));
    // Floating equilibrium: draft h rho_i / rho_w, so the top face is at h (1 - rho_i / rho_w).
    sheet.top_z_m = sheet.thickness_m * (1 - ice.density_kgpm3 / fluid.density_kgpm3);
    sheet.sigma_f_Pa = ice.flexural_strength_Pa.value;
    sheet.sigma_c_Pa = ice.compressive_strength_Pa.value;
  }
  return sheets;
}

}  // namespace icetank::icefield
