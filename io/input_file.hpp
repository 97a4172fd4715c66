#pragma once
// Bounded reading of an input file into memory: the one way every reader (scenario XML, OBJ meshes, floe
// files, sweep descriptions) gets its text.
//
// Why bounded: a path such as /dev/zero or /dev/urandom, a FIFO or a multi-gigabyte file given by mistake
// would otherwise be read until memory runs out and end in a bare std::bad_alloc naming no file. Only regular
// files are read, and only up to a size limit far above any real input of its kind.
#include <cstdint>
#include <string>

namespace icetank {

// Limits [bytes]; docs/scenario.md ("Input limits") gives the reasons.
inline constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t(1) << 30;       // 1 GiB: ~10^7 triangles
inline constexpr std::uint64_t kMaxFloeFileBytes = std::uint64_t(1) << 30;       // 1 GiB: ~10^7 floes
inline constexpr std::uint64_t kMaxScenarioFileBytes = std::uint64_t(64) << 20;  // 64 MiB: hand-written XML

// The whole file. `what` names the kind of file in messages ("mesh file", "floe file", ...). Throws
// InputError naming the path when it does not exist or cannot be opened, is not a regular file (a
// directory, a device such as /dev/zero, a FIFO), is larger than max_bytes, or does not fit in memory.
std::string readInputFile(const std::string& path, const std::string& what, std::uint64_t max_bytes);

}  // namespace icetank
