#pragma once
// Which file `icetank view` sends for a request target (issue 15: it used to send any file on the machine).
//
// Served are only the page's own files: "/" (index.html), "/viewer.js", the two libraries it imports
// (everything below "/node_modules/three/" and "/node_modules/h5wasm/") and the result as "/result.h5".
// A target is percent-decoded once and refused outright when it holds a NUL, a backslash, a control
// character, an empty, "." or ".." segment, or a segment longer than a file name can be. What is left is
// resolved with every symbolic link followed and must still lie inside the viewer folder and be a regular
// file, so a link placed in the folder cannot lead out of it.
#include <filesystem>
#include <string>

namespace icetank::cli {

// The answer for one request target.
struct ViewTarget {
  int status = 404;                  // 200, 400 (malformed), 404 (not served), 414 (target too long)
  std::filesystem::path file;        // with status 200: the resolved file, free of links
  const char* content_type = "application/octet-stream";
};

class ViewFiles {
 public:
  static constexpr std::size_t kMaxTargetChars = 2048;   // longer request targets get 414

  // viewer_dir: the folder of index.html; result_file: the file served as /result.h5. Both must exist.
  ViewFiles(const std::filesystem::path& viewer_dir, const std::filesystem::path& result_file);

  // The file for a request target such as "/node_modules/three/build/three.module.js?v=1". Never throws.
  ViewTarget resolve(const std::string& target) const noexcept;

 private:
  ViewTarget resolveDecoded(const std::string& path) const;

  std::filesystem::path viewer_;   // canonical
  std::filesystem::path result_;   // canonical
};

}  // namespace icetank::cli
