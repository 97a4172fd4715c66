#pragma once
// The value rules every floe obeys, however it was made (generated from <ice>/<ice_field>, or listed in a
// floe file): one definition, used by validateIceField for the scenario's values and by
// validateListedFloes for each floe of a file, so that the two ways in cannot drift apart.
// Each function returns "" when the value is acceptable, otherwise what is wrong and what is expected.
#include "kernels/types/scenario.hpp"

#include <string>

namespace icetank::icefield {

// rho_i in (0, rho_w): ice denser than the water would sink (and 1e308 would overflow the mass).
std::string iceDensityProblem(double density_kgpm3, double water_density_kgpm3);

// h in (0, tank depth]: a floe thicker than the tank is deep cannot float in it.
std::string thicknessProblem(double thickness_m, const TankSpec& tank);

// A strength (flexural, compressive) [Pa]: finite and > 0.
std::string strengthProblem(double strength_Pa);

// Height of a floe's prism centre: within one tank depth of the water surface (z = 0). A floe that far
// above or below the water is a typo (1e308 would overflow every force).
std::string centerHeightProblem(double center_z_m, const TankSpec& tank);

}  // namespace icetank::icefield
