#pragma once
// A strict reader over one pugixml element (internal to io/scenario_reader.cpp).
//
// Every child element and attribute that the reader asks for is marked as used; finish() then rejects
// whatever was not asked for, so a typo ("thicknes_m") is an error that lists the accepted names instead of a
// value silently left at its default. Values are parsed locale-independently (io/detail/text_number.hpp)
// and checked against a range; every error names the file and the element path.
#include <Eigen/Core>

#include <pugixml.hpp>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace icetank::detail {

// Accepted interval of a number; open or closed at each end.
struct Range {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string describe() const;   // "> 0", "in [0, 1]", ...
};
inline Range anyValue() { return {}; }
inline Range positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
inline Range nonNegative() { return {0, std::numeric_limits<double>::infinity(), false, false}; }
inline Range closed(double lo, double hi) { return {lo, hi, false, false}; }
inline Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }

// Shared by all elements of one document: file name for messages, element paths created by overrides.
struct XmlContext {
  std::string file;
  std::set<std::string> override_paths;   // "/scenario/scene/ice/thickness_m", "...@x"
};

// The name of the first attribute that `node` carries twice, or "". XML forbids a repeated attribute, but
// pugixml keeps both for speed, and a reader asking for the name gets the first: refuse it instead of letting
// one value win silently.
std::string duplicateAttribute(pugi::xml_node node);

class XmlElement {
 public:
  // Throws an InputError naming the element and the attribute when `node` repeats an attribute.
  XmlElement(pugi::xml_node node, std::string path, const XmlContext& context);

  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& problem) const;              // at this element
  [[noreturn]] void failAt(const std::string& sub, const std::string& problem) const;   // at path/sub

  // Child element `name` (at most one), marked used.
  std::optional<XmlElement> child(const char* name);
  // All children called `name`, marked used (repeated elements such as mooring lines).
  std::vector<XmlElement> children(const char* name);

  // Child element values; each leaves `value` unchanged when the child is absent and returns whether it was
  // present. The element text is the value (blanks around it ignored).
  bool number(const char* name, double& value, Range range);
  bool integer(const char* name, std::int64_t& value, Range range);
  bool integer(const char* name, int& value, Range range);
  bool unsignedInteger(const char* name, std::uint64_t& value);
  bool boolean(const char* name, bool& value);
  bool text(const char* name, std::string& value);   // may be empty (<csv_file/>)
  // A word from a fixed list, mapped to its value.
  template <class E>
  bool word(const char* name, E& value, std::initializer_list<std::pair<const char*, E>> words) {
    std::string w;
    if (!text(name, w)) return false;
    value = mapWord(path_ + "/" + name, w, words);
    return true;
  }

  // Attributes of this element.
  bool attrNumber(const char* name, double& value, Range range);
  bool attrText(const char* name, std::string& value);
  template <class E>
  bool attrWord(const char* name, E& value, std::initializer_list<std::pair<const char*, E>> words) {
    std::string w;
    if (!attrText(name, w)) return false;
    value = mapWord(path_ + "@" + name, w, words);
    return true;
  }
  // Every attribute not yet used, as (name, number) pairs in document order, marked used.
  std::vector<std::pair<std::string, double>> remainingNumericAttributes(Range range);

  // A 3-vector as attributes (default x, y, z) of child `name`; absent attributes keep their component.
  bool vector3(const char* name, Eigen::Vector3d& value, Range range, const char* a = "x", const char* b = "y",
               const char* c = "z");

  // The element's own text (for leaf elements read through child()).
  std::string ownText() const;
  bool hasOwnText() const { return !ownText().empty(); }

  // Rejects unused children, unused attributes and stray text. Call once all values were read.
  void finish() const;

 private:
  template <class E>
  E mapWord(const std::string& where, const std::string& w,
            std::initializer_list<std::pair<const char*, E>> words) const {
    std::string list;
    for (const auto& [k, v] : words) {
      if (w == k) return v;
      list += (list.empty() ? "" : ", ") + std::string(k);
    }
    failWord(where, w, list);
  }
  [[noreturn]] void failWord(const std::string& where, const std::string& w, const std::string& list) const;
  std::optional<pugi::xml_node> leaf(const char* name);
  std::string overrideNote(const std::string& path) const;

  pugi::xml_node node_;
  std::string path_;
  const XmlContext* context_;
  std::set<std::string> used_children_, used_attributes_;
  std::vector<std::string> asked_children_, asked_attributes_;   // accepted names, for the error message
};

}  // namespace icetank::detail
