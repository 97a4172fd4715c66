// Floe files (io/floe_file.hpp; the format is documented in docs/scenario.md, "Floe files").
#include "io/floe_file.hpp"

#include "io/detail/input_path.hpp"
#include "io/detail/text_number.hpp"
#include "kernels/types/input_error.hpp"
#include "io/input_file.hpp"
#include "kernels/geometry/polygon.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <list>
#include <new>
#include <sstream>
#include <string_view>

namespace icetank {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PartitionTraits = CGAL::Partition_traits_2<Kernel>;
using CgalPolygon = PartitionTraits::Polygon_2;

// Keywords that may follow the outline, with the number of values each accepts.
struct Keyword {
  const char* name;
  std::size_t min_values, max_values;
};
constexpr std::array<Keyword, 7> kKeywords = {{{"thickness_m", 1, 1},
                                               {"velocity_mps", 2, 3},
                                               {"angular_velocity_radps", 1, 3},
                                               {"density_kgpm3", 1, 1},
                                               {"sigma_f_Pa", 1, 1},
                                               {"sigma_c_Pa", 1, 1},
                                               {"center_z_m", 1, 1}}};

const Keyword* findKeyword(std::string_view token) {
  for (const auto& k : kKeywords)
    if (token == k.name) return &k;
  return nullptr;
}

std::string keywordList() {
  std::string s;
  for (const auto& k : kKeywords) s += (s.empty() ? "" : ", ") + std::string(k.name);
  return s;
}

std::vector<std::string_view> splitBlanks(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

// A token that was meant as a number ("1,9", "5abc", "0x10", "nan", "-inf"), not as a keyword.
bool looksNumeric(std::string_view token) {
  const char c = token[0];
  const auto lower = [](std::string_view t) {
    std::string s(t);
    for (char& ch : s) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    return s;
  };
  const std::string l = lower(token[0] == '+' || token[0] == '-' ? token.substr(1) : token);
  return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || l == "nan" || l == "inf" || l == "infinity";
}

// Splits a simple counter-clockwise polygon into convex pieces. Hertel-Mehlhorn (CGAL's approximate
// partition) gives at most four times the optimal number of pieces in linear time; the optimal partition
// (Greene's O(n^4) dynamic programme) is not worth it for outlines of a few dozen vertices.
std::vector<Polygon2> convexPieces(const Polygon2& ccw) {
  CgalPolygon poly;
  for (const auto& v : ccw) poly.push_back(PartitionTraits::Point_2(v.x(), v.y()));
  std::list<CgalPolygon> parts;
  CGAL::approx_convex_partition_2(poly.vertices_begin(), poly.vertices_end(), std::back_inserter(parts));
  std::vector<Polygon2> pieces;
  for (const auto& part : parts) {
    Polygon2 piece;
    for (auto it = part.vertices_begin(); it != part.vertices_end(); ++it) piece.emplace_back(it->x(), it->y());
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

class LineParser {
 public:
  LineParser(const std::string& file, std::size_t line_no, const FloeFileDefaults& defaults)
      : file_(file), where_("line " + std::to_string(line_no)), d_(defaults) {}

  FloeSpec parse(const std::vector<std::string_view>& tokens) {
    std::vector<double> coords;
    std::size_t i = 0;
    double v = 0;
    for (; i < tokens.size() && detail::parseFiniteDouble(tokens[i], v); ++i) coords.push_back(v);
    FloeSpec spec;
    spec.thickness_m = d_.thickness_m;
    spec.density_kgpm3 = d_.density_kgpm3;
    spec.sigma_f_Pa = d_.sigma_f_Pa;
    spec.sigma_c_Pa = d_.sigma_c_Pa;
    spec.material = d_.material;
    bool center_given = false;
    std::vector<std::string_view> seen;
    while (i < tokens.size()) {
      const Keyword* k = findKeyword(tokens[i]);
      if (!k) {
        if (looksNumeric(tokens[i]))
          fail("'" + printableExcerpt(tokens[i], 40) +
               "' is not a finite decimal number (no nan, inf, hexadecimal, trailing "
               "text, or magnitude outside 2.2e-308..1.8e308); expected " +
               (seen.empty() ? std::string("outline coordinates x y [m]")
                             : "the values of keyword " + std::string(seen.back())));
        if (coords.empty() && seen.empty())
          fail("'" + printableExcerpt(tokens[i], 40) +
               "' is not a number: a floe line starts with the outline as x y pairs [m]");
        fail("'" + printableExcerpt(tokens[i], 40) + "' is neither a number nor a keyword; expected one of " +
             keywordList());
      }
      if (std::find(seen.begin(), seen.end(), tokens[i]) != seen.end())
        fail(std::string("keyword ") + k->name + " is given twice");
      seen.push_back(tokens[i]);
      std::vector<double> values;
      for (++i; i < tokens.size() && detail::parseFiniteDouble(tokens[i], v); ++i) values.push_back(v);
      if (values.size() < k->min_values || values.size() > k->max_values) {
        const std::string expected = k->min_values == k->max_values
                                         ? std::to_string(k->min_values)
                                         : std::to_string(k->min_values) + " to " + std::to_string(k->max_values);
        fail(std::string("keyword ") + k->name + " has " + std::to_string(values.size()) + " numeric values; expected " +
             expected);
      }
      apply(*k, values, spec, center_given);
    }
    setOutline(coords, spec);
    if (!center_given && d_.water_density_kgpm3 > 0)
      spec.center_z_m = spec.thickness_m * (0.5 - spec.density_kgpm3 / d_.water_density_kgpm3);
    return spec;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(file_, where_, problem); }

  void positive(const char* name, double value) const {
    if (!(value > 0)) fail(std::string(name) + " = " + std::to_string(value) + "; expected a value > 0");
  }

  void apply(const Keyword& k, const std::vector<double>& values, FloeSpec& spec, bool& center_given) const {
    const std::string_view name = k.name;
    if (name == "thickness_m") {
      positive(k.name, values[0]);
      spec.thickness_m = values[0];
    } else if (name == "velocity_mps") {
      spec.velocity_mps = Eigen::Vector3d(values[0], values[1], values.size() > 2 ? values[2] : 0.0);
    } else if (name == "angular_velocity_radps") {
      if (values.size() == 2) fail("angular_velocity_radps takes 1 value (about z) or 3 values (x y z), not 2");
      spec.angular_velocity_radps =
          values.size() == 1 ? Eigen::Vector3d(0, 0, values[0]) : Eigen::Vector3d(values[0], values[1], values[2]);
    } else if (name == "density_kgpm3") {
      positive(k.name, values[0]);
      spec.density_kgpm3 = values[0];
    } else if (name == "sigma_f_Pa") {
      positive(k.name, values[0]);
      spec.sigma_f_Pa = values[0];
    } else if (name == "sigma_c_Pa") {
      positive(k.name, values[0]);
      spec.sigma_c_Pa = values[0];
    } else if (name == "center_z_m") {
      spec.center_z_m = values[0];
      center_given = true;
    }
  }

  void setOutline(const std::vector<double>& coords, FloeSpec& spec) const {
    if (coords.size() % 2 != 0)
      fail("the outline has an odd number of coordinates (" + std::to_string(coords.size()) +
           "); expected x y pairs [m]");
    Polygon2 p;
    for (std::size_t k = 0; k < coords.size(); k += 2) p.emplace_back(coords[k], coords[k + 1]);
    if (p.size() > 3 && p.front() == p.back()) p.pop_back();   // a closed loop written out: accept it
    if (p.size() < 3)
      fail("the outline has " + std::to_string(p.size()) + " vertices; expected at least 3 (x y pairs [m])");
    Eigen::Vector2d lo = p[0], hi = p[0];
    for (const auto& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    const double extent = (hi - lo).norm();
    const double area = signedArea(p);
    // Relative tolerance: an area below 1e-12 of the bounding box's is rounding noise of a degenerate outline.
    if (!(std::abs(area) > 1e-12 * extent * extent)) fail("the outline has zero area; expected a simple polygon");
    CgalPolygon poly;
    for (const auto& q : p) poly.push_back(PartitionTraits::Point_2(q.x(), q.y()));
    if (!poly.is_simple())
      fail("the outline intersects itself or repeats a vertex; expected a simple polygon (edges meet only at "
           "consecutive vertices)");
    if (area < 0) std::reverse(p.begin(), p.end());
    if (!isConvex(p)) spec.convex_pieces_world_m = convexPieces(p);
    if (d_.breakable_length_ratio > 0 &&
        std::abs(area) > d_.breakable_length_ratio * spec.thickness_m * spec.thickness_m)
      spec.flags |= kFloeBreakable;
    spec.outline_world_m = std::move(p);
  }

  const std::string& file_;
  std::string where_;
  const FloeFileDefaults& d_;
};

std::string formatNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::vector<FloeSpec> readFloeText(const std::string& text, const std::string& source_name,
                                   const FloeFileDefaults& defaults, std::vector<std::uint32_t>* lines) {
  if (lines) lines->clear();
  std::vector<FloeSpec> floes;
  std::size_t line_no = 0, begin = 0;
  const std::string_view all(text);
  while (begin <= all.size()) {
    std::size_t end = all.find('\n', begin);
    if (end == std::string_view::npos) end = all.size();
    std::string_view line = all.substr(begin, end - begin);
    ++line_no;
    begin = end + 1;
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    const auto tokens = splitBlanks(line);
    if (tokens.empty()) continue;
    floes.push_back(LineParser(source_name, line_no, defaults).parse(tokens));
    if (lines) lines->push_back(static_cast<std::uint32_t>(line_no));
  }
  if (floes.empty())
    throw InputError(source_name, "", "the floe file lists no floes; expected one line per floe with its outline");
  return floes;
}

std::vector<FloeSpec> readFloeFile(const std::string& path, const FloeFileDefaults& defaults,
                                   std::vector<std::uint32_t>* lines) {
  detail::rejectDirectory(path, "a floe file (text, one floe a line)");
  const std::string text = readInputFile(path, "floe file", kMaxFloeFileBytes);
  try {
    return readFloeText(text, path, defaults, lines);
  } catch (const std::bad_alloc&) {
    throw InputError(path, "", "the floes of the file do not fit in memory; expected fewer floes");
  }
}

std::string floeFileText(const std::vector<FloeSpec>& floes) {
  std::string out =
      "# icetank floe file: one floe per line, outline x y pairs [m] (counter-clockwise), then keyword values\n";
  for (const auto& f : floes) {
    for (const auto& v : f.outline_world_m) out += formatNumber(v.x()) + ' ' + formatNumber(v.y()) + "  ";
    out += "thickness_m " + formatNumber(f.thickness_m);
    out += " density_kgpm3 " + formatNumber(f.density_kgpm3);
    out += " sigma_f_Pa " + formatNumber(f.sigma_f_Pa);
    out += " sigma_c_Pa " + formatNumber(f.sigma_c_Pa);
    out += " center_z_m " + formatNumber(f.center_z_m);
    out += " velocity_mps";
    for (int k = 0; k < 3; ++k) out += ' ' + formatNumber(f.velocity_mps[k]);
    out += " angular_velocity_radps";
    for (int k = 0; k < 3; ++k) out += ' ' + formatNumber(f.angular_velocity_radps[k]);
    out += '\n';
  }
  return out;
}

void writeFloeFile(const std::string& path, const std::vector<FloeSpec>& floes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "", "cannot create the floe file; expected a writable path");
  out << floeFileText(floes);
  out.close();
  if (!out) throw InputError(path, "", "writing the floe file failed (disk full or path not writable)");
}

}  // namespace icetank
