// Input paths that name a directory (io/detail/input_path.hpp).
#include "io/detail/input_path.hpp"

#include "kernels/types/input_error.hpp"

#include <filesystem>
#include <system_error>

namespace icetank::detail {

void rejectDirectory(const std::string& path, const std::string& expected) {
  std::error_code ec;   // a path that cannot be examined is left to the reader's own "cannot open" message
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory; expected " + expected);
}

}  // namespace icetank::detail
