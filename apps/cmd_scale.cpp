// icetank scale RESULT.h5 --to full|model --out OUT.h5: a copy of a result file converted between model and
// full scale by Froude's rules (io/froude_scaling.hpp), with lambda and the water densities from its /scale.
#include "apps/cli_values.hpp"
#include "apps/commands.hpp"
#include "io/froude_scaling.hpp"
#include "kernels/types/input_error.hpp"

#include <cmath>
#include <iostream>
#include <string>

namespace icetank::cli {

int scaleCommand(const Args& args) {
  std::string in, out, to;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--to") to = optionValue(args, i);
    else if (a == "--out") out = optionValue(args, i);
    else if (!a.empty() && a[0] == '-') throw UnknownOption(a);
    else if (in.empty()) in = a;
    else throw UsageError("one result file only (got '" + in + "' and '" + a + "')");
  }
  if (in.empty()) throw UsageError("no result file given; usage: icetank scale RESULT.h5 --to full --out FULL.h5");
  if (to != "full" && to != "model") throw UsageError("--to wants full or model, got '" + to + "'");
  if (out.empty()) throw UsageError("--out FILE.h5 is required");
  try {
    const ScaleReport r = scaleResultFile(in, out, to == "full" ? ScaleTarget::Full : ScaleTarget::Model);
    const double l = r.scale.lambda, q = r.scale.density_ratio;
    std::cout << "wrote " << out << " at " << to << " scale: lambda " << l << ", rho_full/rho_model " << q << "\n"
              << "factors model -> full: length " << l << ", time and speed " << std::sqrt(l) << ", force "
              << l * l * l * q << ", moment " << l * l * l * l * q << "\n"
              << r.datasets_scaled << " datasets and " << r.attributes_scaled
              << " attributes converted (wall-clock timings and integers unchanged)\n";
  } catch (const InputError& e) {
    std::cerr << "icetank scale: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace icetank::cli
