#pragma once
// Froude scaling of a result file between model and full scale (issue 17, item 5): the Froude similarity
// that ice-tank tests are scaled by (the ITTC's rules). With the geometric scale lambda = L_full / L_model and
// r = rho_full / rho_model (sea water over tank water),
//
//   length  lambda        time, speed  sqrt(lambda)   acceleration  1      angular velocity  1 / sqrt(lambda)
//   force   lambda^3 r    moment, energy  lambda^4 r  mass  lambda^3 r     stress  lambda r   density  r
//
// The conversion is driven by the units the file states: every floating-point dataset is scaled by the factor
// of its `units` attribute, every floating-point attribute by the unit its name ends with (`time_s`,
// `length_m`, ...). Wall-clock quantities (/timings, /summary wall_time_s and realtime_ratio) describe the
// computer, not the tank, and stay as they are; so do integers (ids, counts, offsets). A unit the table
// does not know stops the conversion with the dataset's name, rather than leaving a value unscaled.
#include <optional>
#include <string>

namespace icetank {

struct FroudeScale {
  double lambda = 1;          // geometric scale, full / model
  double density_ratio = 1;   // rho_full / rho_model of the water
};

// Factor from model to full scale of a quantity in `units` ("N", "N m", "m/s", ...), or nullopt if unknown.
std::optional<double> froudeFactor(const std::string& units, const FroudeScale& scale);

// The unit a floating-point attribute's name ends with ("braking_start_time_s" -> "s", "length_m" -> "m"),
// or "" when its name carries none (a ratio, a tolerance: not scaled).
std::string unitsOfAttributeName(const std::string& name);

enum class ScaleTarget { Full, Model };

struct ScaleReport {
  FroudeScale scale;
  std::size_t datasets_scaled = 0, attributes_scaled = 0;
};

// Writes `out_path`: a copy of the result file `in_path` converted to `target` scale. The file's /scale group
// gives lambda and the densities, and its `state` ("model" or "full") must differ from the target.
// Throws InputError (what is wrong with the input, and the fix) or Hdf5Error.
ScaleReport scaleResultFile(const std::string& in_path, const std::string& out_path, ScaleTarget target);

}  // namespace icetank
