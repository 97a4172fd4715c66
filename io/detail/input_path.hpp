#pragma once
// Input paths that name a directory. std::ifstream opens a directory without complaint and then reads
// nothing, so every reader would report "the file is empty" about a folder; each reader calls this first.
#include <string>

namespace icetank::detail {

// Throws an InputError "<path>: is a directory; expected <expected>" when `path` names a directory.
void rejectDirectory(const std::string& path, const std::string& expected);

}  // namespace icetank::detail
