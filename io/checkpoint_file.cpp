// Checkpoint framing (checkpoint_file.hpp).
#include "io/checkpoint_file.hpp"

#include "icetank_build_info.hpp"
#include "kernels/types/input_error.hpp"
#include "io/input_file.hpp"
#include "kernels/math/fnv_hash.hpp"
#include "kernels/state_stream.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace icetank {

namespace {

constexpr char kMagic[] = "ICETANK-CKPT\n";
constexpr std::size_t kMagicBytes = sizeof(kMagic) - 1;
constexpr std::size_t kPrefixBytes = kMagicBytes + sizeof(std::uint32_t) + sizeof(std::uint64_t);

[[noreturn]] void systemError(const std::string& path, const std::string& what) {
  throw std::runtime_error("cannot write checkpoint '" + path + "': " + what + ": " + std::strerror(errno));
}

// Writes all bytes and fsyncs, or throws.
void writeDurably(const std::string& path, const std::vector<unsigned char>& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) systemError(path, "open");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      systemError(path, "write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    systemError(path, "fsync");
  }
  if (::close(fd) != 0) systemError(path, "close");
}

void fsyncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;   // the rename itself has happened; only its durability across a power cut is unsure
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string checkpointBuildId() {
  return std::string("icetank ") + ICETANK_VERSION + " " + ICETANK_BUILD_TYPE + " " + ICETANK_COMPILER;
}

void writeCheckpointFile(const std::string& path, const CheckpointHeader& header,
                         const std::vector<unsigned char>& payload) {
  StateWriter body;
  body.section("header");
  body.putString(header.build_id);
  body.put(header.scenario_fingerprint);
  body.put(header.step);
  body.put(header.time_s);
  body.putString(header.scenario_path);
  body.putString(header.scenario_text);
  body.putString(header.scenario_base_dir);
  body.section("payload");
  body.putVector(payload);

  std::vector<unsigned char> file(kMagic, kMagic + kMagicBytes);
  const std::uint32_t version = kCheckpointFormatVersion;
  const std::uint64_t rest = body.bytes().size();
  const auto* v = reinterpret_cast<const unsigned char*>(&version);
  const auto* r = reinterpret_cast<const unsigned char*>(&rest);
  file.insert(file.end(), v, v + sizeof version);
  file.insert(file.end(), r, r + sizeof rest);
  file.insert(file.end(), body.bytes().begin(), body.bytes().end());
  Fnv1a64 sum;
  sum.mix(file.data(), file.size());
  const auto* s = reinterpret_cast<const unsigned char*>(&sum.value);
  file.insert(file.end(), s, s + sizeof sum.value);

  const std::string tmp = path + ".tmp";
  writeDurably(tmp, file);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) systemError(path, "rename from " + tmp);
  fsyncFolder(std::filesystem::path(path).parent_path());
}

Checkpoint readCheckpointFile(const std::string& path) {
  const std::string bytes = readInputFile(path, "checkpoint", kMaxCheckpointBytes);
  auto refuse = [&](const std::string& problem) -> InputError { return InputError(path, "checkpoint", problem); };
  if (bytes.size() < kMagicBytes || bytes.compare(0, kMagicBytes, kMagic) != 0)
    throw refuse("not an icetank checkpoint (it does not start with the checkpoint magic)");
  if (bytes.size() < kPrefixBytes + sizeof(std::uint64_t))
    throw refuse("truncated: " + std::to_string(bytes.size()) + " bytes is shorter than a checkpoint header");
  std::uint32_t version = 0;
  std::uint64_t rest = 0;
  std::memcpy(&version, bytes.data() + kMagicBytes, sizeof version);
  std::memcpy(&rest, bytes.data() + kMagicBytes + sizeof version, sizeof rest);
  if (version != kCheckpointFormatVersion)
    throw refuse("format version " + std::to_string(version) + "; this build reads version " +
                 std::to_string(kCheckpointFormatVersion));
  const std::uint64_t expected = kPrefixBytes + rest + sizeof(std::uint64_t);
  if (rest > bytes.size() || expected != bytes.size())
    throw refuse("truncated or padded: " + std::to_string(bytes.size()) + " bytes, the header announces " +
                 std::to_string(kPrefixBytes + rest + sizeof(std::uint64_t)));
  Fnv1a64 sum;
  sum.mix(bytes.data(), bytes.size() - sizeof(std::uint64_t));
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  if (stored != sum.value) throw refuse("corrupt: the checksum does not match its content");

  Checkpoint c;
  try {
    StateReader in(reinterpret_cast<const unsigned char*>(bytes.data()) + kPrefixBytes, static_cast<std::size_t>(rest));
    in.section("header");
    c.header.build_id = in.getString();
    if (c.header.build_id != checkpointBuildId())
      throw refuse("written by '" + c.header.build_id + "'; this is '" + checkpointBuildId() +
                   "' (a checkpoint restarts only with the build that wrote it, because the bits of a run depend "
                   "on it)");
    in.get(c.header.scenario_fingerprint);
    in.get(c.header.step);
    in.get(c.header.time_s);
    c.header.scenario_path = in.getString();
    c.header.scenario_text = in.getString();
    c.header.scenario_base_dir = in.getString();
    in.section("payload");
    c.payload = in.getVector<unsigned char>();
    if (!in.atEnd()) in.fail("bytes after the payload");
  } catch (const StateStreamError& e) {
    throw refuse(std::string("inconsistent content: ") + e.what());
  }
  return c;
}

}  // namespace icetank
