// Scenario XML reader (io/scenario_reader.hpp): parse, apply overrides, read the three sections of
// Metrikin Sec. 3.1, then check the rules that tie values together.
#include "io/scenario_reader.hpp"

#include "io/detail/input_path.hpp"
#include "io/detail/scenario_sections.hpp"
#include "io/detail/xml_element.hpp"
#include "kernels/types/input_error.hpp"
#include "io/input_file.hpp"

#include <pugixml.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace icetank {

namespace {

// 1-based line of a byte offset, for parse errors.
std::size_t lineOf(const std::string& text, std::ptrdiff_t offset) {
  std::size_t line = 1;
  for (std::ptrdiff_t i = 0; i < offset && i < static_cast<std::ptrdiff_t>(text.size()); ++i)
    if (text[static_cast<std::size_t>(i)] == '\n') ++line;
  return line;
}

// Sets the element (or attribute after '@') at `path` below the root, creating missing elements.
// Returns the absolute path for messages.
std::string applyOverride(pugi::xml_node root, const ScenarioOverride& o, const std::string& source) {
  std::string path = o.first, attribute;
  if (const auto at = path.find('@'); at != std::string::npos) {
    attribute = path.substr(at + 1);
    path = path.substr(0, at);
  }
  while (!path.empty() && path.front() == '/') path.erase(0, 1);
  if (path.rfind("scenario/", 0) == 0) path.erase(0, 9);   // tolerate the root's name in front
  if (path.empty()) throw InputError(source, "override '" + o.first + "'", "empty path; expected e.g. scene/ice/thickness_m");
  pugi::xml_node node = root;
  std::string absolute = "/scenario";
  std::stringstream parts(path);
  for (std::string name; std::getline(parts, name, '/');) {
    if (name.empty()) throw InputError(source, "override '" + o.first + "'", "empty element name in the path");
    pugi::xml_node next = node.child(name.c_str());
    if (!next) next = node.append_child(name.c_str());
    node = next;
    absolute += "/" + name;
  }
  if (!attribute.empty()) {
    pugi::xml_attribute a = node.attribute(attribute.c_str());
    if (!a) a = node.append_attribute(attribute.c_str());
    a.set_value(o.second.c_str());
    return absolute + "@" + attribute;
  }
  // A value replaces the element's text and attributes: "scene/ice/thickness_m" = "0.7" turns a distribution
  // (<thickness_m dist="normal" .../>) into a constant, as a sweep over thickness means.
  while (node.first_attribute()) node.remove_attribute(node.first_attribute());
  for (pugi::xml_node c = node.first_child(); c;) {
    pugi::xml_node next = c.next_sibling();
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) node.remove_child(c);
    c = next;
  }
  node.append_child(pugi::node_pcdata).set_value(o.second.c_str());
  return absolute;
}

}  // namespace

Scenario readScenarioText(const std::string& xml, const std::string& source_name, const std::string& base_dir,
                          const std::vector<ScenarioOverride>& overrides) {
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(source_name, "", "the scenario is empty; expected an XML document with a <scenario> root");
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_auto);
  if (!parsed)
    throw InputError(source_name, "line " + std::to_string(lineOf(xml, parsed.offset)),
                     std::string("not well-formed XML (") + parsed.description() + "); expected a <scenario> document");
  pugi::xml_node root = doc.document_element();
  if (!root || std::string(root.name()) != "scenario")
    throw InputError(source_name, root ? "/" + std::string(root.name()) : "",
                     "the root element must be <scenario> (with <simulation>, <scene>, <output>)");
  detail::XmlContext context;
  context.file = source_name;
  for (const auto& o : overrides) context.override_paths.insert(applyOverride(root, o, source_name));

  Scenario sc;
  sc.source_path = source_name;
  if (overrides.empty()) {
    sc.source_text = xml;
  } else {
    std::ostringstream out;
    doc.save(out, "  ");
    sc.source_text = out.str();   // what actually ran, overrides included
  }
  detail::XmlElement top(root, "/scenario", context);
  std::string description;
  top.text("description", description);
  if (auto s = top.child("simulation")) detail::readSimulationSection(*s, sc.simulation);
  if (auto s = top.child("scene")) detail::readSceneSection(*s, sc.scene, base_dir);
  if (auto s = top.child("output")) detail::readOutputSection(*s, sc.output);
  top.finish();
  validateScenario(sc, source_name);
  return sc;
}

Scenario readScenarioFile(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  detail::rejectDirectory(path, "a scenario XML file");
  const std::string text = readInputFile(path, "scenario file", kMaxScenarioFileBytes);
  const std::string base = std::filesystem::path(path).parent_path().string();
  return readScenarioText(text, path, base.empty() ? "." : base, overrides);
}

}  // namespace icetank
