// Sweep description reader (sweep_description.hpp, docs/sweep.md): parses <sweep>, rejects unknown elements
// and attributes (typos), and checks value lists and ranges before anything is expanded.
#include "scenarios/sweep/sweep_description.hpp"

#include "io/detail/input_path.hpp"
#include "io/detail/text_number.hpp"
#include "io/detail/xml_element.hpp"
#include "kernels/types/input_error.hpp"
#include "io/input_file.hpp"
#include "kernels/types/scenario.hpp"
#include "scenarios/scene/builtin.hpp"

#include <pugixml.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace icetank {

namespace {

constexpr std::int64_t kMaxValuesPerParameter = 100000;   // a range beyond this is surely a typo
// All parameters together: many long ranges would otherwise fill memory before the run count is checked.
constexpr std::size_t kMaxValuesTotal = 1000000;

std::vector<std::string> splitBlanks(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string token; in >> token;) out.push_back(token);
  return out;
}

// Rejects attributes of `node` that are not in `allowed` (a typo must not be silently ignored).
void checkAttributes(const pugi::xml_node& node, const std::set<std::string>& allowed, const std::string& file,
                     const std::string& element) {
  if (const std::string twice = detail::duplicateAttribute(node); !twice.empty())
    throw InputError(file, element + "@" + twice, "is given twice; expected each attribute at most once");
  for (const pugi::xml_attribute& a : node.attributes()) {
    if (allowed.count(a.name())) continue;
    std::string list;
    for (const auto& s : allowed) list += (list.empty() ? "" : ", ") + s;
    throw InputError(file, element + "@" + a.name(),
                     "unknown attribute; expected " + (list.empty() ? std::string("none") : list));
  }
}

double requireNumber(const std::string& text, const std::string& file, const std::string& element) {
  double v = 0;
  if (!parseSweepNumber(text, &v)) throw InputError(file, element, "'" + text + "' is not a number");
  return v;
}

std::int64_t requireInteger(const std::string& text, const std::string& file, const std::string& element,
                            std::int64_t min_value) {
  const double v = requireNumber(text, file, element);
  if (v != std::floor(v) || v < static_cast<double>(min_value) || v > 9.0e15)
    throw InputError(file, element, "'" + text + "' must be a whole number >= " + std::to_string(min_value));
  return static_cast<std::int64_t>(v);
}

SweepValue makeValue(const std::string& text) {
  SweepValue v;
  v.text = text;
  v.numeric = parseSweepNumber(text, &v.number);
  if (!v.numeric) v.number = 0;
  return v;
}

// <range from to step>: from, from + step, ... up to `to` inclusive (within 1e-9 of a step), each value
// rounded to 12 significant digits so that 0.6 + 3 * 0.1 is written as 0.9.
std::vector<SweepValue> expandRange(const pugi::xml_node& range, const std::string& file, const std::string& el) {
  checkAttributes(range, {"from", "to", "step"}, file, el);
  for (const char* a : {"from", "to", "step"})
    if (!range.attribute(a)) throw InputError(file, el, std::string("missing attribute '") + a + "'");
  const double from = requireNumber(range.attribute("from").value(), file, el + "@from");
  const double to = requireNumber(range.attribute("to").value(), file, el + "@to");
  const double step = requireNumber(range.attribute("step").value(), file, el + "@step");
  if (step == 0) throw InputError(file, el + "@step", "the step must not be 0");
  if ((to - from) * step < 0)
    throw InputError(file, el + "@step",
                     "empty range: from " + formatSweepNumber(from) + " to " + formatSweepNumber(to) + " needs a step of sign " +
                         (to > from ? "+" : "-") + " (got " + formatSweepNumber(step) + ")");
  const double count_real = std::floor((to - from) / step + 1e-9) + 1;
  if (!(count_real <= static_cast<double>(kMaxValuesPerParameter)))
    throw InputError(file, el, "the range has more than " + std::to_string(kMaxValuesPerParameter) + " values");
  std::vector<SweepValue> out;
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(count_real); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.12g", from + static_cast<double>(k) * step);
    out.push_back(makeValue(buf));
  }
  return out;
}

SweepParameter readParameter(const pugi::xml_node& node, const std::string& file, const std::string& el) {
  SweepParameter p;
  p.element = el;
  const std::string kind = node.attribute("kind") ? node.attribute("kind").value() : "value";
  if (kind == "value") {
    checkAttributes(node, {"kind", "path", "name"}, file, el);
    p.path = node.attribute("path").value();
    p.name = node.attribute("name").value();
    if (p.path.empty() && p.name.empty())
      throw InputError(file, el, "a parameter needs path=\"scene/...\" (or name=\"...\" for a value that only feeds "
                                 "a direction parameter's speed)");
    p.kind = p.path.empty() ? SweepParameter::Kind::Free : SweepParameter::Kind::Path;
    if (p.name.empty()) p.name = p.path;
  } else if (kind == "direction") {
    checkAttributes(node, {"kind", "name", "targets", "speed_mps", "speed"}, file, el);
    p.kind = SweepParameter::Kind::Direction;
    p.name = node.attribute("name") ? node.attribute("name").value() : "drift_direction_deg";
    p.targets = node.attribute("targets") ? splitBlanks(node.attribute("targets").value())
                                          : std::vector<std::string>{"scene/fluid/current_mps",
                                                                     "scene/fluid/ice_initial_velocity_mps"};
    if (p.targets.empty()) throw InputError(file, el + "@targets", "needs at least one vector element path");
    for (const auto& t : p.targets)
      if (t.find('@') != std::string::npos)
        throw InputError(file, el + "@targets", "'" + t + "' must name a vector element (its @x and @y are written)");
    const bool has_fixed = static_cast<bool>(node.attribute("speed_mps"));
    const bool has_ref = static_cast<bool>(node.attribute("speed"));
    if (has_fixed == has_ref)
      throw InputError(file, el, "a direction parameter needs exactly one of speed_mps=\"0.5\" (a fixed drift speed) "
                                 "or speed=\"NAME\" (a parameter with name=\"NAME\" and no path)");
    if (has_fixed) p.speed_mps = requireNumber(node.attribute("speed_mps").value(), file, el + "@speed_mps");
    if (has_ref) p.speed_parameter = node.attribute("speed").value();
  } else {
    throw InputError(file, el + "@kind", "unknown kind '" + kind + "'; expected value or direction");
  }
  const pugi::xml_node values = node.child("values"), range = node.child("range");
  for (const pugi::xml_node& c : node.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string n = c.name();
    if (n != "values" && n != "range") throw InputError(file, el + "/" + n, "unknown element; expected <values> or <range>");
  }
  if (static_cast<bool>(values) == static_cast<bool>(range))
    throw InputError(file, el, "needs exactly one of <values>v1 v2 ...</values> or <range from to step/>");
  if (values) {
    for (const auto& t : splitBlanks(values.text().get())) p.values.push_back(makeValue(t));
    if (p.values.empty()) throw InputError(file, el + "/values", "empty value list; expected values separated by blanks");
  } else {
    p.values = expandRange(range, file, el + "/range");
  }
  // A list that mixes numbers and words is a type mismatch whatever the element is.
  std::size_t numeric = 0;
  for (const auto& v : p.values) numeric += v.numeric ? 1 : 0;
  const bool needs_numbers = p.kind != SweepParameter::Kind::Path;
  if ((needs_numbers || numeric > 0) && numeric != p.values.size()) {
    for (const auto& v : p.values)
      if (!v.numeric)
        throw InputError(file, el + (values ? "/values" : "/range"),
                         "'" + v.text + "' is not a number, but " + (needs_numbers ? "this parameter" : "the other values") +
                             " are numeric; expected numbers only");
  }
  return p;
}

}  // namespace

bool parseSweepNumber(const std::string& text, double* value) {
  // The readers' one number parser: strtod would take hexadecimal, follow the C locale and keep subnormals.
  return detail::parseFiniteDouble(text, *value);
}

std::string formatSweepNumber(double value) {
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    if (std::strtod(buf, nullptr) == value) return buf;
  }
  return buf;
}

SweepDescription readSweepText(const std::string& xml, const std::string& file, const std::string& base_dir) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
  if (!parsed) throw InputError(file, "", std::string("not well-formed XML (") + parsed.description() + ")");
  const pugi::xml_node root = doc.document_element();
  if (!root || std::string(root.name()) != "sweep")
    throw InputError(file, root ? "/" + std::string(root.name()) : "", "the root element must be <sweep>");
  checkAttributes(root, {}, file, "/sweep");
  SweepDescription d;
  d.file = file;
  int parameter_count = 0;
  std::size_t value_count = 0;
  std::set<std::string> seen;
  for (const pugi::xml_node& c : root.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string n = c.name();
    const std::string el = "/sweep/" + n;
    if (n == "parameter") {
      d.parameters.push_back(readParameter(c, file, el + "[" + std::to_string(++parameter_count) + "]"));
      value_count += d.parameters.back().values.size();
      if (value_count > kMaxValuesTotal)
        throw InputError(file, d.parameters.back().element,
                         "the parameters list more than " + std::to_string(kMaxValuesTotal) +
                             " values together; expected fewer (a sweep of that size is surely a typo)");
      continue;
    }
    if (!seen.insert(n).second) throw InputError(file, el, "given twice");
    const std::string text = c.text().get();
    if (n == "base") {
      checkAttributes(c, {}, file, el);
      d.base = splitBlanks(text).empty() ? "" : splitBlanks(text)[0];
    } else if (n == "combine") {
      checkAttributes(c, {}, file, el);
      const auto t = splitBlanks(text);
      if (t.size() == 1 && t[0] == "grid") d.combine = SweepDescription::Combine::Grid;
      else if (t.size() == 1 && t[0] == "zip") d.combine = SweepDescription::Combine::Zip;
      else throw InputError(file, el, "'" + text + "' is not a combination; expected grid or zip");
    } else if (n == "seed") {
      checkAttributes(c, {"rule", "base", "paths"}, file, el);
      const std::string rule = c.attribute("rule") ? c.attribute("rule").value() : "fixed";
      if (rule == "scenario") d.seed_rule = SweepDescription::SeedRule::Scenario;
      else if (rule == "fixed") d.seed_rule = SweepDescription::SeedRule::Fixed;
      else if (rule == "per_run") d.seed_rule = SweepDescription::SeedRule::PerRun;
      else if (rule == "base_plus_index") d.seed_rule = SweepDescription::SeedRule::BasePlusIndex;
      else throw InputError(file, el + "@rule", "unknown rule '" + rule + "'; expected scenario, fixed, per_run or base_plus_index");
      if (d.seed_rule != SweepDescription::SeedRule::Scenario) {
        if (!c.attribute("base")) throw InputError(file, el + "@base", "missing; expected a whole number >= 0");
        d.seed_base = static_cast<std::uint64_t>(requireInteger(c.attribute("base").value(), file, el + "@base", 0));
      }
      if (c.attribute("paths")) d.seed_paths = splitBlanks(c.attribute("paths").value());
      if (d.seed_paths.empty()) throw InputError(file, el + "@paths", "needs at least one element path");
    } else if (n == "steps") {
      checkAttributes(c, {}, file, el);
      d.steps = requireInteger(text, file, el, 1);
      if (d.steps > kMaxSteps)
        throw InputError(file, el, "'" + text + "' is more than the limit of " + std::to_string(kMaxSteps) +
                                       " steps (docs/scenario.md, run length)");
    } else if (n == "threads_per_run") {
      checkAttributes(c, {}, file, el);
      d.threads_per_run = static_cast<int>(requireInteger(text, file, el, 1));
    } else if (n == "percentile") {
      checkAttributes(c, {}, file, el);
      d.percentile = requireNumber(text, file, el);
      if (d.percentile < 0 || d.percentile > 100) throw InputError(file, el, "must lie in 0..100");
    } else {
      throw InputError(file, el, "unknown element; expected base, parameter, combine, seed, steps, threads_per_run, percentile");
    }
  }
  if (d.base.empty()) throw InputError(file, "/sweep/base", "missing; expected a scenario file or a built-in scenario name");
  if (findBuiltinScenario(d.base)) {
    d.base_builtin = true;
    d.base_path = d.base;
  } else {
    const std::filesystem::path p(d.base);
    d.base_path = p.is_absolute() ? p.string() : (std::filesystem::path(base_dir) / p).lexically_normal().string();
    if (!std::filesystem::is_regular_file(d.base_path))
      throw InputError(file, "/sweep/base", "'" + d.base + "' is neither a readable file (looked for " + d.base_path +
                                                ") nor a built-in scenario name");
  }
  if (d.parameters.empty()) throw InputError(file, "/sweep", "no <parameter>; a sweep needs at least one");
  // Names are dataset names and speed references: unique; speed references must name a Free parameter.
  std::set<std::string> names, paths;
  for (const auto& p : d.parameters) {
    if (!names.insert(p.name).second) throw InputError(file, p.element, "parameter name '" + p.name + "' is used twice");
    if (p.kind == SweepParameter::Kind::Path && !paths.insert(p.path).second)
      throw InputError(file, p.element, "path '" + p.path + "' is swept twice");
  }
  for (const auto& p : d.parameters) {
    if (p.kind == SweepParameter::Kind::Direction && !p.speed_parameter.empty()) {
      bool found = false;
      for (const auto& q : d.parameters) found |= q.kind == SweepParameter::Kind::Free && q.name == p.speed_parameter;
      if (!found) throw InputError(file, p.element + "@speed", "no parameter with name=\"" + p.speed_parameter + "\" and no path");
    }
    if (p.kind == SweepParameter::Kind::Free) {
      bool used = false;
      for (const auto& q : d.parameters) used |= q.kind == SweepParameter::Kind::Direction && q.speed_parameter == p.name;
      if (!used) throw InputError(file, p.element, "has no path and no direction parameter uses it as speed=\"" + p.name + "\"");
    }
  }
  if (d.combine == SweepDescription::Combine::Zip)
    for (const auto& p : d.parameters)
      if (p.values.size() != d.parameters.front().values.size())
        throw InputError(file, p.element, "zip needs equally long value lists: " + std::to_string(p.values.size()) +
                                              " values here, " + std::to_string(d.parameters.front().values.size()) +
                                              " in " + d.parameters.front().element);
  return d;
}

SweepDescription readSweepFile(const std::string& path) {
  detail::rejectDirectory(path, "a sweep XML file");
  const std::string text = readInputFile(path, "sweep file", kMaxScenarioFileBytes);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return readSweepText(text, path, dir.empty() ? "." : dir);
}

}  // namespace icetank
