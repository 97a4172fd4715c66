#include "kernels/types/input_error.hpp"

#include <sstream>

namespace icetank {

namespace {
std::string compose(const std::string& file, const std::string& element, const std::string& problem) {
  std::string m = file.empty() ? std::string("<built-in>") : file;
  if (!element.empty()) m += ": " + element;
  return m + ": " + problem;
}
}  // namespace

InputError::InputError(std::string file, std::string element, const std::string& problem)
    : std::runtime_error(compose(file, element, problem)), file_(std::move(file)), element_(std::move(element)) {}

std::string printableExcerpt(std::string_view text, std::size_t max_chars) {
  std::string s;
  for (char c : text.substr(0, max_chars)) s += (c >= 32 && c < 127) ? c : '?';
  return text.size() > max_chars ? s + "..." : s;
}

std::string messageNumber(double value) {
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

}  // namespace icetank
