#include "scenarios/bench/bench_fracture_scene.hpp"

#include "fracture/plate_formulas.hpp"
#include "kernels/random.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace icetank {

void makeFractureBenchScene(const FractureBenchOptions& o, World& w, CrushingPatches& patches) {
  if (o.floes < 0 || o.columns < 0 || o.two_patches_every < 0)
    throw std::invalid_argument("makeFractureBenchScene: floes, columns and two_patches_every must be >= 0");
  w.env.water_density_kgpm3 = 1025;
  w.ice_materials = {IceMaterial{900, 5e9, 0.3}};
  const double h = 0.5, area_m2 = 0.5;
  const PlateProperties plate = plateProperties(h, 5e9, 0.3, 1025, 9.81);
  const double p_star_N =
      5e5 * M_PI * h * h / (6 * wedgeStressFactor(loadRadius_m(area_m2) / characteristicLength_m(plate)));
  const int cols = o.columns > 0 ? o.columns : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(o.floes))));
  std::vector<FloeSpec> specs;
  specs.reserve(static_cast<std::size_t>(o.floes));
  for (int i = 0; i < o.floes; ++i) {
    CounterRng rng(2024, RandomStream::IceField, 0, static_cast<std::uint64_t>(i));
    const double x0 = 20.0 * (i % cols), y0 = 20.0 * (i / cols);
    const double wd = rng.uniform(8, 14), hg = rng.uniform(8, 14);
    FloeSpec s;
    s.outline_world_m = {{x0, y0}, {x0 + wd, y0}, {x0 + wd, y0 + hg}, {x0 + 0.3 * wd, y0 + 0.8 * hg}, {x0, y0 + hg}};
    s.thickness_m = h;
    s.flags = kFloeBreakable;
    if (o.drift) s.velocity_mps = Eigen::Vector3d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), 0);
    specs.push_back(s);
  }
  w.floes.append(specs);
  patches.patches.clear();
  for (std::int64_t f = 0; f < w.floes.size(); ++f) {
    CounterRng rng(7, RandomStream::IceField, 1, static_cast<std::uint64_t>(f));
    const Polygon2& outline = specs[static_cast<std::size_t>(f)].outline_world_m;
    const int n_patches = o.two_patches_every > 0 && f % o.two_patches_every == 0 ? 2 : 1;
    for (int k = 0; k < n_patches; ++k) {
      CrushingPatch p;
      p.ice = floeHandle(f);
      p.floe_index = f;
      p.area_m2 = area_m2;
      p.load_point_m = Eigen::Vector3d(rng.uniform(outline[0].x() + 0.5, outline[1].x() - 0.5), outline[0].y() + 0.3, 0);
      p.normal = Eigen::Vector3d(rng.uniform(-0.5, 0.5), -1, 1).normalized();
      const double P = rng.uniform(0.3, 4.0) * p_star_N;
      p.force_N = Eigen::Vector3d(0, 0.5 * P, -P);
      patches.patches.push_back(p);
    }
  }
}

}  // namespace icetank
