#pragma once
// Films of a result (issue 17, item 7): frames are piped as raw RGB into Debian's ffmpeg, which encodes
// H.264 in yuv420p (the pixel format every browser and player decodes; ffmpeg's default for RGB input,
// yuv444p, is refused by many) in an MP4 with its index at the front (+faststart: plays while loading).
// yuv420p halves the chroma resolution in both directions, so both dimensions must be even: an odd frame
// gets its last column or row repeated (evenFrame). ffmpeg is run directly (posix_spawnp, no shell), so
// the output path needs no quoting.
#include "io/png_writer.hpp"

#include <string>
#include <sys/types.h>

namespace icetank::cli {

// `image` grown to even width and height by repeating its last column and row (unchanged when even).
RgbImage evenFrame(const RgbImage& image);

class MovieEncoder {
 public:
  // Starts `ffmpeg` (from PATH) writing `mp4_path` at `fps` frames per second, frames of width x height
  // (even). Throws std::runtime_error when ffmpeg cannot be started (with the package to install).
  MovieEncoder(const std::string& mp4_path, int width, int height, double fps);
  ~MovieEncoder();   // ends ffmpeg if finish() was not called (the file is then incomplete)
  MovieEncoder(const MovieEncoder&) = delete;
  MovieEncoder& operator=(const MovieEncoder&) = delete;

  // One frame, of the size given at construction. Throws std::runtime_error if ffmpeg has stopped.
  void addFrame(const RgbImage& frame);
  // Closes the pipe and waits for ffmpeg; throws std::runtime_error with its exit status if it failed.
  void finish();

  int frames() const { return frames_; }

 private:
  std::string path_;
  int width_, height_;
  int pipe_fd_ = -1;
  pid_t pid_ = -1;
  int frames_ = 0;
};

}  // namespace icetank::cli
