// Output directory rules (io/output_directory.hpp).
#include "io/output_directory.hpp"

#include <filesystem>
#include <system_error>

namespace icetank {

namespace {
namespace fs = std::filesystem;

// Kernel file systems: files there are devices or settings, never results (as root, "/dev/sda" would be
// overwritten).
bool inKernelFileSystem(const fs::path& canonical) {
  for (const char* top : {"/dev", "/proc", "/sys"}) {
    const fs::path t(top);
    auto c = canonical.begin();
    bool below = true;
    for (auto p = t.begin(); p != t.end(); ++p, ++c)
      if (c == canonical.end() || *c != *p) {
        below = false;
        break;
      }
    if (below) return true;
  }
  return false;
}
}  // namespace

std::string outputDirectoryProblem(const std::string& dir) {
  if (dir.empty()) return "is empty; expected a directory path";
  std::error_code ec;
  fs::path resolved = fs::absolute(dir, ec);
  if (!ec) resolved = fs::weakly_canonical(resolved, ec);   // follows links and "..": "/tmp/../" is "/"
  if (ec) return "'" + dir + "' cannot be resolved (" + ec.message() + "); expected a directory path";
  if (resolved == resolved.root_path())
    return "'" + dir + "' is the filesystem root; expected a folder of its own for the result files";
  if (inKernelFileSystem(resolved))
    return "'" + dir + "' lies in /dev, /proc or /sys; expected a folder for the result files";
  const fs::file_status st = fs::status(resolved, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    return "'" + dir + "' exists and is not a directory; expected a directory (or a path to create one at)";
  return "";
}

}  // namespace icetank
