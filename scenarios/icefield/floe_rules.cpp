// Per-floe value rules (scenarios/icefield/floe_rules.hpp).
#include "scenarios/icefield/floe_rules.hpp"

#include "kernels/types/input_error.hpp"

#include <cmath>

namespace icetank::icefield {

namespace {}  // namespace

std::string iceDensityProblem(double density_kgpm3, double water_density_kgpm3) {
  if (density_kgpm3 > 0 && water_density_kgpm3 > 0 && density_kgpm3 < water_density_kgpm3) return "";
  return "ice density " + messageNumber(density_kgpm3) + " kg/m^3 must be positive and below the water density " +
         messageNumber(water_density_kgpm3) + " kg/m^3, or the ice would not float";
}

std::string thicknessProblem(double thickness_m, const TankSpec& tank) {
  if (std::isfinite(thickness_m) && thickness_m > 0 && thickness_m <= tank.depth_m) return "";
  return "thickness " + messageNumber(thickness_m) + " m must be positive and at most the tank depth " +
         messageNumber(tank.depth_m) + " m (/scenario/scene/tank/depth_m)";
}

std::string strengthProblem(double strength_Pa) {
  if (std::isfinite(strength_Pa) && strength_Pa > 0) return "";
  return "strength " + messageNumber(strength_Pa) + " Pa must be a finite number > 0";
}

std::string centerHeightProblem(double center_z_m, const TankSpec& tank) {
  if (std::isfinite(center_z_m) && std::abs(center_z_m) <= tank.depth_m) return "";
  return "centre height " + messageNumber(center_z_m) + " m must lie within one tank depth (" +
         messageNumber(tank.depth_m) + " m) of the water surface z = 0";
}

}  // namespace icetank::icefield
