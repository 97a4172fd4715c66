#pragma once
// The progress output of `icetank run` (issue 17, item 6). On a terminal one line is rewritten in place
// (carriage return) at each whole percent; to a file or a pipe, where carriage returns pile up into one
// unreadable line, a plain line is written at each 10 % and at least every `plain_interval_s` of wall time.
#include <cstdint>
#include <cstdio>
#include <string>

namespace icetank::cli {

// What one progress line shows, besides the percentage and the time left.
struct ProgressState {
  double time_s = 0;   // simulated time
  std::int64_t floes = 0, contacts = 0, fractures = 0;
};

class ProgressLine {
 public:
  // `terminal`: whether `out` is a terminal (isatty); `plain_interval_s`: longest wall-time gap between plain lines.
  ProgressLine(std::FILE* out, bool terminal, double plain_interval_s = 30.0);

  // After step `done` of `total`, `elapsed_s` of wall time into the run: writes a line when one is due.
  void update(std::int64_t done, std::int64_t total, double elapsed_s, const ProgressState& state);
  // Ends the in-place line with a newline (terminal only; plain lines end with their own).
  void finish();

  std::int64_t linesWritten() const { return lines_; }

 private:
  std::FILE* out_;
  bool terminal_;
  double plain_interval_s_;
  int last_percent_ = -1;
  double last_line_s_ = 0;
  std::int64_t lines_ = 0;
};

// "42 s", "3 min 07 s", "2 h 05 min".
std::string formatDuration(double seconds);

}  // namespace icetank::cli
