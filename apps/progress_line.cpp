// Progress output of `icetank run` (apps/progress_line.hpp).
#include "apps/progress_line.hpp"

namespace icetank::cli {

std::string formatDuration(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%d min %02d s", int(s) / 60, int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%d h %02d min", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}

ProgressLine::ProgressLine(std::FILE* out, bool terminal, double plain_interval_s)
    : out_(out), terminal_(terminal), plain_interval_s_(plain_interval_s) {}

void ProgressLine::update(std::int64_t done, std::int64_t total, double elapsed_s, const ProgressState& st) {
  const int percent = total > 0 ? static_cast<int>(100 * done / total) : 100;
  if (percent == last_percent_) return;
  // A plain line at each 10 %, at the end, or when the last one is plain_interval_s old (a slow run).
  const bool decade = percent / 10 != last_percent_ / 10 || last_percent_ < 0 || percent == 100;
  if (!terminal_ && !decade && elapsed_s - last_line_s_ < plain_interval_s_) return;
  last_percent_ = percent;
  last_line_s_ = elapsed_s;
  const double left = done > 0 ? elapsed_s * static_cast<double>(total - done) / static_cast<double>(done) : 0;
  std::fprintf(out_, "%s%3d %%  t = %7.2f s  floes %lld  contacts %lld  fractures %lld  time left %s%s",
               terminal_ ? "\r" : "", percent, st.time_s, static_cast<long long>(st.floes),
               static_cast<long long>(st.contacts), static_cast<long long>(st.fractures),
               formatDuration(left).c_str(), terminal_ ? "     " : "\n");
  std::fflush(out_);
  ++lines_;
}

void ProgressLine::finish() {
  if (terminal_ && lines_ > 0) std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace icetank::cli
