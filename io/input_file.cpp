// Bounded input file reading (io/input_file.hpp).
#include "io/input_file.hpp"

#include "kernels/types/input_error.hpp"

#include <filesystem>
#include <fstream>
#include <new>
#include <system_error>

namespace icetank {

namespace {
std::string mebibytes(std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }
}  // namespace

std::string readInputFile(const std::string& path, const std::string& what, std::uint64_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);   // follows symlinks: the target is what is read
  if (ec || !fs::exists(st))
    throw InputError(path, "", "cannot open the " + what + ": no such file; expected a readable regular file");
  if (fs::is_directory(st))
    throw InputError(path, "", "is a directory, not a " + what + "; expected the path of a regular file");
  if (!fs::is_regular_file(st))
    throw InputError(path, "", "is not a regular file (a device, FIFO or socket), so it is not read as a " + what +
                                   "; expected the path of a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "", "cannot open the " + what + " (" + ec.message() + ")");
  if (size > max_bytes)
    throw InputError(path, "", "the " + what + " has " + std::to_string(size) + " bytes, more than the limit of " +
                                   mebibytes(max_bytes) + " (docs/scenario.md, Input limits); expected a smaller file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the " + what + "; expected a readable file");
  try {
    // Read at most max_bytes + 1, so that a file growing while it is read is still caught by the limit.
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
    char extra[4096];
    while (in.read(extra, sizeof extra) || in.gcount() > 0) {
      if (text.size() + static_cast<std::size_t>(in.gcount()) > max_bytes)
        throw InputError(path, "", "the " + what + " grew beyond the limit of " + mebibytes(max_bytes) +
                                       " while it was read; expected a file that is not being written");
      text.append(extra, static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) throw InputError(path, "", "reading the " + what + " failed (an I/O error)");
    return text;
  } catch (const std::bad_alloc&) {
    throw InputError(path, "", "the " + what + " of " + std::to_string(size) +
                                   " bytes does not fit in memory; expected a smaller file or more memory");
  }
}

}  // namespace icetank
