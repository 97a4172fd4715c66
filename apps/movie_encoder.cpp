// Films through ffmpeg (apps/movie_encoder.hpp).
#include "apps/movie_encoder.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace icetank::cli {

RgbImage evenFrame(const RgbImage& in) {
  const int w = in.width + (in.width % 2), h = in.height + (in.height % 2);
  if (w == in.width && h == in.height) return in;
  RgbImage out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = in.pixel(std::min(x, in.width - 1), std::min(y, in.height - 1));
      out.set(x, y, p[0], p[1], p[2]);
    }
  return out;
}

MovieEncoder::MovieEncoder(const std::string& mp4_path, int width, int height, double fps)
    : path_(mp4_path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw std::invalid_argument("movie frames must have even, positive dimensions (evenFrame)");
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
  const std::string size = std::to_string(width) + "x" + std::to_string(height), rate = std::to_string(fps);
  std::vector<std::string> args = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pixel_format", "rgb24", "-video_size", size,
                                   "-framerate", rate, "-i", "pipe:0",
                                   "-c:v", "libx264", "-pix_fmt", "yuv420p", "-movflags", "+faststart", mp4_path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  const int rc = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw std::runtime_error(std::string("cannot run ffmpeg (") + std::strerror(rc) +
                             "); install it (Debian: apt-get install ffmpeg) or use --every N for PNG frames");
  }
  pipe_fd_ = fds[1];
  // A dead ffmpeg must give a write error here, not kill icetank with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
}

MovieEncoder::~MovieEncoder() {
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  if (pid_ > 0) {
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

void MovieEncoder::addFrame(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("movie frame of " + std::to_string(frame.width) + " x " + std::to_string(frame.height) +
                                " px in a film of " + std::to_string(width_) + " x " + std::to_string(height_));
  const auto* p = frame.rgb.data();
  std::size_t left = frame.rgb.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("ffmpeg stopped reading frames while writing '" + path_ + "' (see its message above)");
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void MovieEncoder::finish() {
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  const pid_t pid = pid_;
  pid_ = -1;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("ffmpeg failed writing '" + path_ + "' (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
}

}  // namespace icetank::cli
