// SVG top view of a generated field (cf. Metrikin 2014, Fig. 15). Coordinates are metres in the viewBox
// with y negated (SVG's y points down); strokes do not scale, so thin outlines stay visible on large fields.
#include "scenarios/icefield/ice_field.hpp"

#include "kernels/types/input_error.hpp"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace icetank {

namespace {
void polygonElement(std::ostringstream& o, const std::vector<Eigen::Vector2d>& v, const char* style) {
  o << "<polygon class=\"" << style << "\" points=\"";
  for (const Eigen::Vector2d& p : v) o << p.x() << ',' << -p.y() << ' ';
  o << "\"/>\n";
}
}  // namespace

std::string iceFieldSvg(const IceFieldResult& field, const IceFieldSpec& spec, const TankSpec& tank) {
  const double margin_m = 0.02 * std::max(tank.length_m, tank.width_m);
  const double x0 = -margin_m, y0 = -0.5 * tank.width_m - margin_m;
  const double w = tank.length_m + 2 * margin_m, h = tank.width_m + 2 * margin_m;
  const double pixels_wide = 1600, pixels_high = std::max(80.0, pixels_wide * h / w);
  std::ostringstream o;
  o << std::setprecision(7);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << pixels_wide << "\" height=\"" << pixels_high
    << "\" viewBox=\"" << x0 << ' ' << -(y0 + h) << ' ' << w << ' ' << h << "\">\n"
    << "<title>icetank ice field: " << iceFieldKindName(spec.kind) << ", " << field.stats.floe_count
    << " floes, concentration " << field.stats.achieved_concentration << "</title>\n"
    << "<style>polygon,rect{vector-effect:non-scaling-stroke}"
       ".tank{fill:#0b3d5c;stroke:#000;stroke-width:2}"
       ".region{fill:none;stroke:#ffcc00;stroke-width:1;stroke-dasharray:6 4}"
       ".level{fill:#cfe3f0;stroke:#6d8fa6;stroke-width:1}"
       ".floe{fill:#eef5fa;stroke:#6d8fa6;stroke-width:0.5}</style>\n";
  o << "<rect class=\"tank\" x=\"0\" y=\"" << -0.5 * tank.width_m << "\" width=\"" << tank.length_m
    << "\" height=\"" << tank.width_m << "\"/>\n";
  for (const LevelIce& l : field.level_ice) polygonElement(o, l.outline_m, "level");
  for (const FloeSpec& f : field.floes) polygonElement(o, f.outline_world_m, "floe");
  o << "<rect class=\"region\" x=\"" << spec.x_min_m << "\" y=\"" << -spec.y_max_m << "\" width=\""
    << spec.x_max_m - spec.x_min_m << "\" height=\"" << spec.y_max_m - spec.y_min_m << "\"/>\n";
  o << "</svg>\n";
  return o.str();
}

void writeIceFieldSvg(const std::string& path, const IceFieldResult& field, const IceFieldSpec& spec,
                      const TankSpec& tank) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot open the SVG file for writing (does the folder exist?)");
  out << iceFieldSvg(field, spec, tank);
  if (!out) throw InputError(path, "", "writing the SVG file failed (disk full?)");
}

}  // namespace icetank
