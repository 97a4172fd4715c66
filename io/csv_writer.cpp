// CSV output of Metrikin Sec. 6.1 (see csv_writer.hpp).
#include "io/csv_writer.hpp"

#include "kernels/types/input_error.hpp"

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cstring>

#include <unistd.h>

namespace icetank {

std::vector<std::string> csvChannelGroups() {
  std::vector<std::string> out;
  for (const auto& c : kCsvColumns)
    if (std::find(out.begin(), out.end(), c.group) == out.end()) out.emplace_back(c.group);
  return out;
}

std::vector<std::string> resolveChannelGroups(const std::vector<std::string>& channels,
                                              const std::string& scenario_file) {
  const std::vector<std::string> all = csvChannelGroups();
  if (channels.empty()) return all;
  for (const std::string& ch : channels) {
    if (std::find(all.begin(), all.end(), ch) == all.end()) {
      std::string expected;
      for (const auto& g : all) expected += (expected.empty() ? "" : ", ") + g;
      throw InputError(scenario_file, "/scenario/output/channels",
                       "unknown channel '" + ch + "'; expected any of: " + expected + " (or none for all)");
    }
  }
  std::vector<std::string> out;   // column order, duplicates dropped
  for (const auto& g : all)
    if (std::find(channels.begin(), channels.end(), g) != channels.end()) out.push_back(g);
  return out;
}

CsvWriter::CsvWriter(const std::string& path, int digits, const std::vector<std::string>& channels,
                     const std::string& scenario_file, std::int64_t resume_at_bytes)
    : path_(path), digits_(digits) {
  if (digits < 0 || digits > 17)
    throw InputError(scenario_file, "/scenario/output/digits",
                     "digits after the decimal point must be 0..17 (17 reproduces a double), got " +
                         std::to_string(digits));
  const std::vector<std::string> groups = resolveChannelGroups(channels, scenario_file);
  for (const auto& c : kCsvColumns)
    if (std::find(groups.begin(), groups.end(), c.group) != groups.end()) columns_.push_back(&c);

  header_ = {"time [s]", "step [-]"};
  for (const CsvVectorColumn* c : columns_)
    for (const char* comp : c->components) header_.push_back(std::string(c->stem) + "_" + comp + " [" + c->unit + "]");

  if (resume_at_bytes >= 0) {
    // Keep the rows up to the checkpoint, drop those a killed run wrote after it.
    file_ = std::fopen(path.c_str(), "r+");
    const bool long_enough = file_ && std::fseek(file_, 0, SEEK_END) == 0 && std::ftell(file_) >= resume_at_bytes;
    if (!long_enough || ::ftruncate(::fileno(file_), resume_at_bytes) != 0 || std::fseek(file_, 0, SEEK_END) != 0 ||
        std::ftell(file_) != resume_at_bytes) {
      const std::string why = file_ && !long_enough ? "the file is shorter than that" : std::strerror(errno);
      if (file_) std::fclose(file_);
      file_ = nullptr;
      throw InputError(path, "csv_file", "cannot continue the time series of the checkpoint at byte " +
                                             std::to_string(resume_at_bytes) + ": " + why);
    }
    return;
  }
  file_ = std::fopen(path.c_str(), "w");
  if (!file_)
    throw InputError(scenario_file, "/scenario/output/csv_file",
                     "cannot open '" + path + "' for writing: " + std::strerror(errno));
  std::string line;
  for (std::size_t i = 0; i < header_.size(); ++i) line += (i ? "," : "") + header_[i];
  line += "\n";
  std::fputs(line.c_str(), file_);
}

CsvWriter::~CsvWriter() { close(); }

std::int64_t CsvWriter::bytesWritten() {
  if (!file_) return -1;
  std::fflush(file_);
  return static_cast<std::int64_t>(std::ftell(file_));
}

void CsvWriter::writeRow(const StepRecord& r) {
  if (!file_) return;
  // Fixed-point as the paper's output (Sec. 6.1), "%.*f": exact decimal rounding of the double by the C
  // library, independent of locale-free stream state.
  char buf[400];
  line_.clear();
  std::snprintf(buf, sizeof buf, "%.*f,%" PRId64, digits_, r.time_s, static_cast<std::int64_t>(r.step));
  line_ += buf;
  for (const CsvVectorColumn* c : columns_) {
    const Eigen::Vector3d& v = r.*(c->member);
    for (int k = 0; k < 3; ++k) {
      std::snprintf(buf, sizeof buf, ",%.*f", digits_, v[k]);
      line_ += buf;
    }
  }
  line_ += '\n';
  std::fwrite(line_.data(), 1, line_.size(), file_);
}

void CsvWriter::flush() {
  if (file_) std::fflush(file_);
}

void CsvWriter::close() {
  if (!file_) return;
  std::fclose(file_);
  file_ = nullptr;
}

}  // namespace icetank
