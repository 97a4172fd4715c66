#pragma once
// Length thresholds of the fracture model (Metrikin Sec. 5.5), which the paper fixes at model scale.
// They scale with the scenario's geometric scale factor so that model and full scale both work:
// lengths with the scale, areas with its square.
namespace icetank {

struct FractureThresholds {
  double flake_area_m2;          // pieces smaller than this are deleted (paper: 2e-4 m^2)
  double cleaning_edge_m;        // Alg. 10 removes edges shorter than this (paper: 5 mm)
  double triangle_area_m2;       // triangles of a concave decomposition below this are dropped (1e-5 m^2)
  double vertex_guard_m;         // splitting-ray vertex guard (1e-6 m)
  double crack_inset_m;          // crack start moved inwards (0.1 mm)
};

// geometric_scale = 1 reproduces the paper's values.
FractureThresholds scaledThresholds(double geometric_scale);

}  // namespace icetank
