// Strict XML element reading (io/detail/xml_element.hpp).
#include "io/detail/xml_element.hpp"

#include "io/detail/text_number.hpp"
#include "kernels/types/input_error.hpp"

#include <algorithm>
#include <cmath>

namespace icetank::detail {

namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::string s;
  for (const auto& n : sorted) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + messageNumber(lo) + ", " + messageNumber(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + messageNumber(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + messageNumber(hi);
  return "a finite number";
}

std::string duplicateAttribute(pugi::xml_node node) {
  std::set<std::string> seen;
  for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute())
    if (!seen.insert(a.name()).second) return a.name();
  return "";
}

XmlElement::XmlElement(pugi::xml_node node, std::string path, const XmlContext& context)
    : node_(node), path_(std::move(path)), context_(&context) {
  if (const std::string twice = duplicateAttribute(node_); !twice.empty())
    failAt("@" + twice, "is given twice on <" + std::string(node_.name()) +
                            ">; expected each attribute at most once (which value should win is unclear)");
}

std::string XmlElement::overrideNote(const std::string& path) const {
  return context_->override_paths.count(path) ? " (this value comes from an override)" : "";
}

void XmlElement::fail(const std::string& problem) const {
  throw InputError(context_->file, path_, problem + overrideNote(path_));
}

void XmlElement::failAt(const std::string& sub, const std::string& problem) const {
  const std::string p = path_ + (sub.empty() || sub[0] == '@' ? "" : "/") + sub;
  throw InputError(context_->file, p, problem + overrideNote(p));
}

void XmlElement::failWord(const std::string& where, const std::string& w, const std::string& list) const {
  throw InputError(context_->file, where,
                   "'" + printableExcerpt(w, 60) + "' is not accepted; expected one of " + list + overrideNote(where));
}

std::optional<XmlElement> XmlElement::child(const char* name) {
  asked_children_.emplace_back(name);
  pugi::xml_node found;
  for (pugi::xml_node c = node_.child(name); c; c = c.next_sibling(name)) {
    if (found) failAt(name, "is given twice; expected it at most once");
    found = c;
  }
  if (!found) return std::nullopt;
  used_children_.insert(name);
  return XmlElement(found, path_ + "/" + name, *context_);
}

std::vector<XmlElement> XmlElement::children(const char* name) {
  asked_children_.emplace_back(name);
  std::vector<XmlElement> out;
  std::size_t k = 0;
  for (pugi::xml_node c = node_.child(name); c; c = c.next_sibling(name), ++k)
    out.emplace_back(c, path_ + "/" + name + "[" + std::to_string(k + 1) + "]", *context_);
  if (!out.empty()) used_children_.insert(name);
  return out;
}

std::optional<pugi::xml_node> XmlElement::leaf(const char* name) {
  auto c = child(name);
  if (!c) return std::nullopt;
  c->finish();   // a leaf has no children or attributes
  return c->node_;
}

std::string XmlElement::ownText() const {
  std::string s;
  for (pugi::xml_node c = node_.first_child(); c; c = c.next_sibling())
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) s += c.value();
  return std::string(trimBlanks(s));
}

bool XmlElement::number(const char* name, double& value, Range range) {
  const auto n = leaf(name);
  if (!n) return false;
  XmlElement e(*n, path_ + "/" + name, *context_);
  const std::string t = e.ownText();
  double v = 0;
  if (!parseFiniteDouble(t, v))
    e.fail("'" + printableExcerpt(t, 60) + "' is not a number; expected a number " + range.describe());
  if (!range.contains(v)) e.fail(messageNumber(v) + " is out of range; expected a number " + range.describe());
  value = v;
  return true;
}

bool XmlElement::integer(const char* name, std::int64_t& value, Range range) {
  const auto n = leaf(name);
  if (!n) return false;
  XmlElement e(*n, path_ + "/" + name, *context_);
  const std::string t = e.ownText();
  std::int64_t v = 0;
  if (!parseInt64(t, v))
    e.fail("'" + printableExcerpt(t, 60) + "' is not an integer; expected an integer " + range.describe());
  if (!range.contains(static_cast<double>(v)))
    e.fail(std::to_string(v) + " is out of range; expected an integer " + range.describe());
  value = v;
  return true;
}

bool XmlElement::integer(const char* name, int& value, Range range) {
  std::int64_t v = value;
  const Range clamped{std::max(range.lo, -2147483648.0), std::min(range.hi, 2147483647.0), range.lo_open,
                      range.hi_open};
  if (!integer(name, v, clamped)) return false;
  value = static_cast<int>(v);
  return true;
}

bool XmlElement::unsignedInteger(const char* name, std::uint64_t& value) {
  const auto n = leaf(name);
  if (!n) return false;
  XmlElement e(*n, path_ + "/" + name, *context_);
  const std::string t = e.ownText();
  if (!parseUint64(t, value)) e.fail("'" + printableExcerpt(t, 60) + "' is not an integer; expected an integer >= 0");
  return true;
}

bool XmlElement::boolean(const char* name, bool& value) {
  return word(name, value, {{"true", true}, {"false", false}, {"yes", true}, {"no", false}, {"1", true}, {"0", false}});
}

bool XmlElement::text(const char* name, std::string& value) {
  const auto n = leaf(name);
  if (!n) return false;
  value = XmlElement(*n, path_ + "/" + name, *context_).ownText();
  return true;
}

bool XmlElement::attrText(const char* name, std::string& value) {
  asked_attributes_.emplace_back(name);
  const pugi::xml_attribute a = node_.attribute(name);
  if (!a) return false;
  used_attributes_.insert(name);
  value = std::string(trimBlanks(a.value()));
  return true;
}

bool XmlElement::attrNumber(const char* name, double& value, Range range) {
  std::string t;
  if (!attrText(name, t)) return false;
  double v = 0;
  const std::string where = std::string("@") + name;
  if (!parseFiniteDouble(t, v))
    failAt(where, "'" + printableExcerpt(t, 60) + "' is not a number; expected a number " + range.describe());
  if (!range.contains(v)) failAt(where, messageNumber(v) + " is out of range; expected a number " + range.describe());
  value = v;
  return true;
}

std::vector<std::pair<std::string, double>> XmlElement::remainingNumericAttributes(Range range) {
  std::vector<std::pair<std::string, double>> out;
  for (pugi::xml_attribute a = node_.first_attribute(); a; a = a.next_attribute()) {
    const std::string name = a.name();
    if (used_attributes_.count(name)) continue;
    double v = 0;
    attrNumber(name.c_str(), v, range);
    out.emplace_back(name, v);
  }
  return out;
}

bool XmlElement::vector3(const char* name, Eigen::Vector3d& value, Range range, const char* a, const char* b,
                         const char* c) {
  auto e = child(name);
  if (!e) return false;
  if (e->hasOwnText())
    e->fail("takes its components as attributes, like <" + std::string(name) + " " + a + "=\"0\" " + b + "=\"0\" " + c +
            "=\"0\"/>");
  e->attrNumber(a, value[0], range);
  e->attrNumber(b, value[1], range);
  e->attrNumber(c, value[2], range);
  e->finish();
  return true;
}

void XmlElement::finish() const {
  for (pugi::xml_node c = node_.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_element) {
      if (!used_children_.count(c.name()))
        failAt(c.name(), "unknown element; expected one of: " + joinNames(asked_children_));
    } else if ((c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) && !asked_children_.empty() &&
               !trimBlanks(c.value()).empty()) {
      fail("holds text '" + printableExcerpt(std::string(trimBlanks(c.value())), 60) +
           "'; expected only child elements");
    }
  }
  for (pugi::xml_attribute a = node_.first_attribute(); a; a = a.next_attribute())
    if (!used_attributes_.count(a.name()))
      failAt(std::string("@") + a.name(), "unknown attribute; expected " +
                                             (asked_attributes_.empty() ? std::string("no attributes here")
                                                                        : "one of: " + joinNames(asked_attributes_)));
}

}  // namespace icetank::detail
