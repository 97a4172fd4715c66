#pragma once
// Floe files: a hand-writable plain-text list of ice floes, one per line (docs/scenario.md, "Floe files").
// They seed the `file` ice field (<ice_field kind="file">) and let `icetank field --floes` save a generated
// field so that it can be edited and re-used. Format, in short:
//
//   # comment (anything after '#')
//   x0 y0  x1 y1  x2 y2 ...  [thickness_m H] [velocity_mps VX VY [VZ]] [angular_velocity_radps WZ | WX WY WZ]
//                            [density_kgpm3 R] [sigma_f_Pa S] [sigma_c_Pa S] [center_z_m Z]
//
// The outline is in the world xy plane [m], either winding (stored counter-clockwise); it must be a simple
// polygon with at least 3 vertices and non-zero area. A concave outline is split into convex pieces here
// (CGAL's Hertel-Mehlhorn partition), as FloeSpec requires.
#include "kernels/world/floes.hpp"

#include <string>
#include <vector>

namespace icetank {

// Values for what a floe line leaves out (the scenario's <ice> section supplies them).
struct FloeFileDefaults {
  double thickness_m = 1.0;             // h, > 0
  double density_kgpm3 = 900.0;         // rho_i, > 0
  double sigma_f_Pa = 5e5;              // flexural strength, > 0
  double sigma_c_Pa = 2e6;              // compressive strength, > 0
  double water_density_kgpm3 = 1025.0;  // > 0: floes start at their floating equilibrium; 0: centre at z = 0
  double breakable_length_ratio = 0;    // > 0: flag floes with area > ratio * h^2 breakable (Sec. 5.2); 0: none
  std::uint16_t material = 0;           // index into World::ice_materials for every floe of the file
};

// Reads a floe file (a regular file of at most kMaxFloeFileBytes, io/input_file.hpp). Throws InputError
// naming the file and line (wrong value count, non-numeric value, unknown keyword, < 3 vertices, zero-area or
// self-intersecting outline, non-positive thickness, ...). `lines`, when given, receives each floe's 1-based
// line, so that later checks (tank, overlap, vessel: scenarios/icefield/floe_list_validation.hpp) can name it.
std::vector<FloeSpec> readFloeFile(const std::string& path, const FloeFileDefaults& defaults,
                                   std::vector<std::uint32_t>* lines = nullptr);

// The same parser over text already in memory; `source_name` is used in error messages.
std::vector<FloeSpec> readFloeText(const std::string& text, const std::string& source_name,
                                   const FloeFileDefaults& defaults, std::vector<std::uint32_t>* lines = nullptr);

// Writes floes in the format readFloeFile reads, every value explicit and with 17 significant digits, so
// that reading the file back gives the same outlines and values bit for bit. Throws InputError if the
// file cannot be written.
void writeFloeFile(const std::string& path, const std::vector<FloeSpec>& floes);

// The text writeFloeFile writes.
std::string floeFileText(const std::vector<FloeSpec>& floes);

}  // namespace icetank
