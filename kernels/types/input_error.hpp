#pragma once
// The one exception type for bad user input: scenario values, meshes, floe files, sweep descriptions.
// The message always names the file, the element (XML path, OBJ line or group, floe-file line) and what
// would be accepted, so the user can fix the input without reading the source.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace icetank {

class InputError : public std::runtime_error {
 public:
  // file: path of the offending file ("" for built-in input); element: XML path like
  // "/scenario/scene/ice/thickness_m", "line 12", "group 'bow'"; problem: what is wrong and what is expected.
  InputError(std::string file, std::string element, const std::string& problem);
  const std::string& file() const { return file_; }
  const std::string& element() const { return element_; }

 private:
  std::string file_, element_;
};

// A number as every input message prints it: 10 significant digits, so that a value quoted back to the user
// reads as they wrote it (0.1, not 0.10000000000000001) and two messages about one value agree.
std::string messageNumber(double value);

// Text from a file as a message may quote it: printable ASCII only (other bytes become '?', so binary input
// cannot garble the terminal), at most max_chars of it, "..." when cut.
std::string printableExcerpt(std::string_view text, std::size_t max_chars);

}  // namespace icetank
