// Froude scaling of a result file (io/froude_scaling.hpp).
#include "io/froude_scaling.hpp"

#include "io/hdf5_file.hpp"
#include "kernels/types/input_error.hpp"

#include <cmath>
#include <filesystem>
#include <system_error>
#include <vector>

namespace icetank {

namespace {

// Exponents of lambda and of the density ratio per unit, as the writers spell the units.
struct UnitRule {
  const char* units;
  double lambda_power, density_power;
};
constexpr UnitRule kRules[] = {
    {"1", 0, 0},       {"rad", 0, 0},     {"m", 1, 0},      {"m^2", 2, 0},     {"m^3", 3, 0},
    {"s", 0.5, 0},     {"m/s", 0.5, 0},   {"m/s^2", 0, 0},  {"rad/s", -0.5, 0}, {"N", 3, 1},
    {"N m", 4, 1},     {"J", 4, 1},       {"kg", 3, 1},     {"Pa", 1, 1},      {"kg/m^3", 0, 1},
    {"N s", 3.5, 1},
};

// Attribute-name endings and the units they stand for (shared/STYLE.md rule 6: names carry units).
struct NameSuffix {
  const char* suffix;
  const char* units;
};
constexpr NameSuffix kSuffixes[] = {
    {"_mps2", "m/s^2"}, {"_radps", "rad/s"}, {"_mps", "m/s"}, {"_kgpm3", "kg/m^3"}, {"_Nm", "N m"},
    {"_Pa", "Pa"},      {"_kg", "kg"},       {"_rad", "rad"}, {"_m", "m"},          {"_s", "s"},
    {"_N", "N"},        {"_J", "J"},
};

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// Objects that describe the computer or the scaling itself, never scaled.
bool wallClockDataset(const std::string& path) { return path.rfind("/timings/", 0) == 0; }
bool unscaledAttribute(const std::string& object, const std::string& name) {
  return object == "/scale" || name == "wall_time_s" || name == "realtime_ratio";
}

struct Converter {
  Hdf5File& file;
  FroudeScale scale;
  bool inverse;   // full -> model
  ScaleReport report;

  double factor(const std::string& units, const std::string& what) const {
    const std::optional<double> f = froudeFactor(units, scale);
    if (!f)
      throw InputError(file.path(), what,
                       "has units '" + units + "', which the Froude conversion does not know (io/froude_scaling.cpp)");
    return inverse ? 1.0 / *f : *f;
  }

  void attributes(const std::string& object) {
    for (const std::string& name : file.attributeNames(object)) {
      if (unscaledAttribute(object, name) || !file.isDoubleAttribute(object, name)) continue;
      const std::string units = unitsOfAttributeName(name);
      if (units.empty()) continue;
      const double f = factor(units, object + "@" + name);
      if (f == 1.0) continue;
      file.setAttribute(object, name, file.doubleAttribute(object, name) * f);
      ++report.attributes_scaled;
    }
  }

  void dataset(const std::string& path) {
    attributes(path);
    if (wallClockDataset(path) || !file.isFloatDataset(path)) return;
    if (!file.hasAttribute(path, "units"))
      throw InputError(file.path(), path, "has no units attribute, so its scale is unknown");
    const double f = factor(file.stringAttribute(path, "units"), path);
    if (f == 1.0) return;
    std::vector<double> v = file.read<double>(path);
    for (double& x : v) x *= f;
    file.overwriteDataset(path, v);
    ++report.datasets_scaled;
  }

  void group(const std::string& path) {
    attributes(path);
    for (const std::string& name : file.listGroup(path)) {
      const std::string child = (path == "/" ? "" : path) + "/" + name;
      if (file.isDataset(child)) dataset(child);
      else group(child);
    }
  }
};

}  // namespace

std::optional<double> froudeFactor(const std::string& units, const FroudeScale& s) {
  for (const UnitRule& r : kRules)
    if (units == r.units) return std::pow(s.lambda, r.lambda_power) * std::pow(s.density_ratio, r.density_power);
  return std::nullopt;
}

std::string unitsOfAttributeName(const std::string& name) {
  for (const NameSuffix& n : kSuffixes)
    if (endsWith(name, n.suffix)) return n.units;
  return "";
}

ScaleReport scaleResultFile(const std::string& in_path, const std::string& out_path, ScaleTarget target) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(out_path, ec) && fs::equivalent(in_path, out_path, ec))
    throw InputError(out_path, "", "is the input file itself; give another --out");
  FroudeScale scale;
  std::string state;
  {
    const Hdf5File in(in_path, Hdf5File::Mode::ReadOnly);
    if (!in.exists("/scale"))
      throw InputError(in_path, "/scale", "is missing: the file predates Froude scaling; run the scenario again");
    state = in.stringAttribute("/scale", "state");
    scale.lambda = in.doubleAttribute("/scale", "lambda");
    const double rho_model = in.doubleAttribute("/scale", "model_water_density_kgpm3");
    const double rho_full = in.doubleAttribute("/scale", "full_water_density_kgpm3");
    if (!(scale.lambda > 0) || !std::isfinite(scale.lambda) || !(rho_model > 0) || !(rho_full > 0) ||
        !std::isfinite(rho_model) || !std::isfinite(rho_full))
      throw InputError(in_path, "/scale", "holds a lambda or density that is not a positive number");
    scale.density_ratio = rho_full / rho_model;
  }
  const std::string to = target == ScaleTarget::Full ? "full" : "model";
  if (state == to) throw InputError(in_path, "/scale@state", "is already '" + to + "' scale");
  if (state != "model" && state != "full")
    throw InputError(in_path, "/scale@state", "is '" + state + "'; expected 'model' or 'full'");

  // Copy, then convert the copy in place: everything the conversion does not touch (strings, integers,
  // chunking, compression) stays as the writer made it.
  fs::copy_file(in_path, out_path, fs::copy_options::overwrite_existing, ec);
  if (ec) throw InputError(out_path, "", "cannot be written: " + ec.message());
  try {
    Hdf5File out(out_path, Hdf5File::Mode::ReadWrite);
    Converter c{out, scale, target == ScaleTarget::Model, {}};
    c.report.scale = scale;
    c.group("/");
    out.setAttribute("/scale", "state", to);
    out.close();
    return c.report;
  } catch (...) {
    fs::remove(out_path, ec);   // no half-converted file left behind
    throw;
  }
}

}  // namespace icetank
