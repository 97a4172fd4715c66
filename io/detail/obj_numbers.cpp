// Strict numeric fields of OBJ text (io/detail/obj_numbers.hpp).
#include "io/detail/obj_numbers.hpp"

#include "io/detail/text_number.hpp"
#include "kernels/types/input_error.hpp"

#include <cstdint>
#include <vector>

namespace icetank::detail {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !isBlank(line[j])) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

class LineCheck {
 public:
  LineCheck(const std::string& path, std::size_t line_no) : path_(path), where_("line " + std::to_string(line_no)) {}

  // `v`, `vn`, `vt`: a count of finite numbers from the allowed set.
  void numbers(const std::vector<std::string_view>& t, std::initializer_list<std::size_t> counts,
               const char* expected) const {
    const std::size_t n = t.size() - 1;
    bool count_ok = false;
    for (std::size_t c : counts) count_ok |= n == c;
    for (std::size_t k = 1; k < t.size(); ++k) {
      double v = 0;
      if (!parseFiniteDouble(t[k], v))
        fail("field " + std::to_string(k) + " of the `" + std::string(t[0]) + "` line, '" + printableExcerpt(t[k], 40) +
             "', is not a finite decimal number (no nan, inf, hexadecimal, trailing text, or magnitude outside "
             "2.2e-308..1.8e308); expected " +
             expected);
    }
    if (!count_ok)
      fail("the `" + std::string(t[0]) + "` line has " + std::to_string(n) + " numbers; expected " + expected);
  }

  // `f`: corners v[/vt[/vn]] with non-zero integer indices (negative ones count back from the last vertex).
  void face(const std::vector<std::string_view>& t) const {
    for (std::size_t k = 1; k < t.size(); ++k) {
      std::string_view rest = t[k];
      for (int part = 0; part < 3; ++part) {
        const std::size_t slash = rest.find('/');
        const std::string_view index = rest.substr(0, slash);
        std::int64_t i = 0;
        // Only the texture index may be empty ("7//3"); the vertex index never.
        const bool may_be_empty = part == 1 && slash != std::string_view::npos;
        if (!(index.empty() && may_be_empty) && (!parseInt64(index, i) || i == 0 || i > INT32_MAX || i < -INT32_MAX))
          fail("corner " + std::to_string(k) + " of the `f` line, '" + printableExcerpt(t[k], 40) +
               "', is not v, v/vt, v//vn or v/vt/vn with non-zero integer indices; expected e.g. 1 2 3 or 1/1/1");
        if (slash == std::string_view::npos) break;
        rest = rest.substr(slash + 1);
        if (part == 2)
          fail("corner " + std::to_string(k) + " of the `f` line, '" + printableExcerpt(t[k], 40) +
               "', has more than 3 indices");
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(path_, where_, problem); }
  const std::string& path_;
  std::string where_;
};

}  // namespace

void checkObjNumbers(std::string_view text, const std::string& path) {
  std::size_t begin = 0, line_no = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_no;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const auto t = tokens(line);
    if (t.empty()) continue;
    const LineCheck check(path, line_no);
    if (t[0] == "v") check.numbers(t, {3, 4, 6}, "x y z [w | r g b] (finite numbers, x y z in metres before scaling)");
    else if (t[0] == "vn") check.numbers(t, {3}, "nx ny nz (finite numbers)");
    else if (t[0] == "vt") check.numbers(t, {1, 2, 3}, "u [v [w]] (finite numbers)");
    else if (t[0] == "f") check.face(t);
  }
}

}  // namespace icetank::detail
