#pragma once
// The checkpoint file of a run (docs/output.md "Checkpoints"): a header that says what the state belongs to,
// then the state stream of the stages (kernels/state_stream.hpp), framed so that a restart can trust it:
//
//   "ICETANK-CKPT\n"  13-byte magic
//   uint32            format version (kCheckpointFormatVersion)
//   uint64            byte count of the rest up to the checksum
//   header            as a state stream: build id, scenario fingerprint, step, time, scenario path and text
//   payload           the stages' state stream
//   uint64            FNV-1a 64 of every byte before it
//
// The whole file is checked (size, magic, version, checksum) before one byte of state is used, so a
// truncated or corrupted file is refused with a message, never half loaded. Writing goes to FILE.tmp, is
// fsync'ed and renamed over FILE (then the folder is fsync'ed): a kill during the write leaves the previous
// checkpoint intact.
#include <cstdint>
#include <string>
#include <vector>

namespace icetank {

inline constexpr std::uint32_t kCheckpointFormatVersion = 2;   // 2: every-step vessel contacts in the writer state
// Far above the state of 10^6 floes (about 1 GB); a bound against a wrong path such as /dev/zero.
inline constexpr std::uint64_t kMaxCheckpointBytes = std::uint64_t(64) << 30;

struct CheckpointHeader {
  std::string build_id;                  // checkpointBuildId() of the writer
  std::uint64_t scenario_fingerprint = 0;
  std::int64_t step = 0;
  double time_s = 0;
  std::string scenario_path;             // Scenario::source_path ("" for a built-in one)
  std::string scenario_text;             // Scenario::source_text: the XML that ran, overrides included
  std::string scenario_base_dir;         // folder that relative mesh and floe paths were resolved against
};

struct Checkpoint {
  CheckpointHeader header;
  std::vector<unsigned char> payload;
};

// Version, build type and compiler of this binary: the bits of a run depend on them, so a checkpoint is
// restarted only by the build that wrote it.
std::string checkpointBuildId();

// Writes atomically (see above). Throws std::runtime_error naming the file when it cannot.
void writeCheckpointFile(const std::string& path, const CheckpointHeader& header,
                         const std::vector<unsigned char>& payload);
// Reads and checks a checkpoint, including that it was written by this build. Throws InputError naming the
// file and what is wrong (not a checkpoint, truncated, corrupt, other format version or build).
Checkpoint readCheckpointFile(const std::string& path);

}  // namespace icetank
