// Input checks of the ice field (Metrikin Sec. 4.3: "Before generating the ice field the software checks
// that the requested rectangular region of the ice field is fully contained inside the ice tank
// boundaries"), plus everything a generator needs to terminate and to make valid floes. Each failure is an
// InputError naming the XML element and what would be accepted.
#include "scenarios/icefield/ice_field.hpp"

#include "kernels/types/input_error.hpp"
#include "scenarios/icefield/candidate_polygon.hpp"
#include "scenarios/icefield/floe_rules.hpp"
#include "scenarios/icefield/size_distribution.hpp"

#include <cmath>
#include <sstream>

namespace icetank {

namespace {

const std::string kField = "/scenario/scene/ice_field/";
const std::string kIce = "/scenario/scene/ice/";
constexpr double kMaxFloes = 5e7;   // beyond this the field would not fit in memory as FloeSpecs

struct Checker {
  const std::string& file;
  template <class T>
  std::string str(T v) const {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  void require(bool ok, const std::string& element, const std::string& problem) const {
    if (!ok) throw InputError(file, element, problem);
  }
  void distribution(const Distribution& d, const std::string& element) const {
    require(std::isfinite(d.value) && d.value > 0, element,
            "value " + str(d.value) + " must be a positive number (mean, median or constant)");
    require(std::isfinite(d.spread) && d.spread >= 0, element, "spread " + str(d.spread) + " must be >= 0");
    require(d.min <= d.max, element, "bounds min " + str(d.min) + " > max " + str(d.max));
    require(d.max > 0, element, "upper bound " + str(d.max) + " must be positive");
  }
};

bool isBroken(IceFieldSpec::Kind k) {
  return k == IceFieldSpec::Kind::Random || k == IceFieldSpec::Kind::Grid ||
         k == IceFieldSpec::Kind::SizeDistributed || k == IceFieldSpec::Kind::Dense;
}

}  // namespace

void validateIceField(const IceFieldSpec& s, const IceProperties& ice, const FluidProperties& fluid,
                      const TankSpec& tank, const std::string& file) {
  const Checker c{file};
  if (s.kind == IceFieldSpec::Kind::None) return;

  // Ice and water (every kind makes ice).
  // The per-floe rules are those a floe file obeys too (floe_rules.hpp).
  const std::string density_problem = icefield::iceDensityProblem(ice.density_kgpm3, fluid.density_kgpm3);
  c.require(density_problem.empty(), kIce + "density_kgpm3", density_problem);
  c.distribution(ice.thickness_m, kIce + "thickness_m");
  const std::string thickness_problem = icefield::thicknessProblem(ice.thickness_m.value, tank);
  c.require(thickness_problem.empty(), kIce + "thickness_m", thickness_problem);
  c.distribution(ice.flexural_strength_Pa, kIce + "flexural_strength_Pa");
  c.distribution(ice.compressive_strength_Pa, kIce + "compressive_strength_Pa");
  c.require(ice.breakable_length_ratio >= 0, kIce + "breakable_length_ratio",
            "must be >= 0 (a floe is breakable when area > ratio * h^2)");

  if (s.kind == IceFieldSpec::Kind::File) {
    c.require(!s.floe_file_path.empty(), kField + "floe_file", "a file field needs the path of a floe file");
    return;
  }

  // The field rectangle, inside the tank (Sec. 4.3; tank region [0, L] x [-W/2, W/2]).
  c.require(s.x_min_m < s.x_max_m, kField + "x_max_m",
            "x_max_m " + c.str(s.x_max_m) + " must be greater than x_min_m " + c.str(s.x_min_m));
  c.require(s.y_min_m < s.y_max_m, kField + "y_max_m",
            "y_max_m " + c.str(s.y_max_m) + " must be greater than y_min_m " + c.str(s.y_min_m));
  const double half_w = 0.5 * tank.width_m;
  c.require(s.x_min_m >= 0 && s.x_max_m <= tank.length_m, kField + (s.x_min_m < 0 ? "x_min_m" : "x_max_m"),
            "the field [" + c.str(s.x_min_m) + ", " + c.str(s.x_max_m) + "] m must lie inside the tank [0, " +
                c.str(tank.length_m) + "] m along x");
  c.require(s.y_min_m >= -half_w && s.y_max_m <= half_w, kField + (s.y_min_m < -half_w ? "y_min_m" : "y_max_m"),
            "the field [" + c.str(s.y_min_m) + ", " + c.str(s.y_max_m) + "] m must lie inside the tank [" +
                c.str(-half_w) + ", " + c.str(half_w) + "] m along y");

  if (s.kind == IceFieldSpec::Kind::Level) {
    const double h_end = ice.thickness_m.value * (1 + s.level_thickness_slope * (s.x_max_m - s.x_min_m));
    c.require(std::isfinite(s.level_thickness_slope) && h_end > 0, kField + "level_thickness_slope",
              "slope " + c.str(s.level_thickness_slope) + " 1/m makes the thickness " + c.str(h_end) +
                  " m at the far end; it must stay positive");
    return;
  }
  if (!isBroken(s.kind)) return;

  c.require(s.concentration > 0 && s.concentration <= 1, kField + "concentration",
            "concentration " + c.str(s.concentration) + " must be in (0, 1]");
  c.require(s.d_min_m >= kMinFloeSize_m, kField + "d_min_m",
            "d_min_m " + c.str(s.d_min_m) + " m must be at least " + c.str(kMinFloeSize_m) +
                " m (docs/scenario.md, Input limits)");
  c.require(s.d_max_m >= s.d_min_m, kField + "d_min_m",
            "d_min_m " + c.str(s.d_min_m) + " must not exceed d_max_m " + c.str(s.d_max_m));
  c.require(s.d_lim >= 1, kField + "d_lim", "d_lim " + c.str(s.d_lim) + " (largest side ratio) must be >= 1");
  const bool polygonal = s.shape == IceFieldSpec::Shape::Polygonal;
  c.require(!polygonal || (s.n_ver >= 3 && s.n_ver <= icefield::kMaxCandidateVertices), kField + "n_ver",
            "n_ver " + c.str(s.n_ver) + " must be in [3, " + c.str(icefield::kMaxCandidateVertices) + "]");
  c.require(s.t_m >= 0 && s.t_m < 0.5, kField + "t_m",
            "t " + c.str(s.t_m) + " is a spacing on the unit square of Fig. 13 and must be in [0, 0.5)");
  c.require(s.margin_b_m >= 0, kField + "margin_b_m", "margin b must be >= 0");

  // Upper bounds: a generation that cannot reach its target does all of this work (docs/scenario.md).
  const auto count = [&](std::int64_t v, std::int64_t lo, std::int64_t hi, const char* name) {
    c.require(v >= lo && v <= hi, kField + name,
              std::string(name) + " " + c.str(v) + " must be in [" + c.str(lo) + ", " + c.str(hi) +
                  "] (docs/scenario.md, Input limits: the bound keeps a generation that cannot reach its target "
                  "finite)");
  };
  if (s.kind == IceFieldSpec::Kind::Random || s.kind == IceFieldSpec::Kind::SizeDistributed)
    count(s.n_fails, 1, kMaxFailedPlacements, "n_fails");
  if (s.kind == IceFieldSpec::Kind::Random) {
    count(s.n_size, 1, kMaxSizeClasses, "n_size");
    count(s.n_expand, 0, kMaxExpandSteps, "n_expand");
    count(s.n_trials, 0, kMaxTrials, "n_trials");
    const double work = static_cast<double>(s.n_size) * static_cast<double>(s.n_fails) *
                        static_cast<double>(s.n_trials + 1) * static_cast<double>(s.n_expand + 1);
    c.require(work <= kMaxPlacementWork, kField + "n_fails",
              "n_size * n_fails * (n_trials + 1) * (n_expand + 1) = " + c.str(work) + " candidate expansions exceed " +
                  c.str(kMaxPlacementWork) + " (docs/scenario.md, Input limits); lower n_fails or n_trials");
    c.require(s.j_pos >= 0, kField + "j_pos", "j_pos must be >= 0");
    c.require(s.j_rot >= 0, kField + "j_rot", "j_rot must be >= 0");
  }
  if (s.kind == IceFieldSpec::Kind::Grid)
    c.require(s.grid_jitter >= 0 && s.grid_jitter < 0.5, kField + "grid_jitter",
              "grid_jitter " + c.str(s.grid_jitter) + " must be in [0, 0.5) (a fraction of the cell size)");
  if (s.kind == IceFieldSpec::Kind::SizeDistributed || s.kind == IceFieldSpec::Kind::Dense) {
    if (s.size_law == IceFieldSpec::SizeLaw::PowerLaw)
      c.require(std::isfinite(s.size_exponent), kField + "size_exponent", "must be a finite number");
    else
      c.require(s.size_median_m > 0 && s.size_sigma >= 0, kField + "size_median_m",
                "the lognormal law needs size_median_m > 0 and size_sigma >= 0");
  }
  // Expected number of floes: a field far beyond memory is a typo (d_min in mm instead of m, ...).
  const double area_m2 = s.concentration * (s.x_max_m - s.x_min_m) * (s.y_max_m - s.y_min_m);
  const double per_floe_m2 = (s.kind == IceFieldSpec::Kind::SizeDistributed || s.kind == IceFieldSpec::Kind::Dense)
                                 ? icefield::meanSquaredSize(s)
                                 : (s.kind == IceFieldSpec::Kind::Grid ? s.d_max_m * s.d_max_m : s.d_min_m * s.d_min_m);
  c.require(area_m2 / per_floe_m2 <= kMaxFloes, kField + "d_min_m",
            "the field would need about " + c.str(area_m2 / per_floe_m2) + " floes (more than " + c.str(kMaxFloes) +
                "); check the units of d_min_m / d_max_m");
}

}  // namespace icetank
