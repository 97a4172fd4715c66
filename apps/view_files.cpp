// The files `icetank view` serves (apps/view_files.hpp).
#include "apps/view_files.hpp"

#include <climits>
#include <system_error>
#include <vector>

namespace icetank::cli {

namespace {

namespace fs = std::filesystem;

// Top-level names of the viewer folder that the page loads; a trailing '/' admits a whole subtree.
const char* const kServed[] = {"index.html", "viewer.js", "node_modules/three/", "node_modules/h5wasm/"};

const char* contentType(const fs::path& p) {
  const std::string e = p.extension().string();
  if (e == ".html") return "text/html; charset=utf-8";
  if (e == ".js" || e == ".mjs") return "text/javascript; charset=utf-8";
  if (e == ".json" || e == ".map") return "application/json";
  if (e == ".wasm") return "application/wasm";
  if (e == ".css") return "text/css";
  if (e == ".png") return "image/png";
  return "application/octet-stream";
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// "%2e%2E" -> "..": false on a malformed escape. Decoded once only, so "%252e" stays "%2e" (a name).
bool percentDecode(const std::string& in, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out += in[i];
      continue;
    }
    if (i + 2 >= in.size()) return false;
    const int hi = hexDigit(in[i + 1]), lo = hexDigit(in[i + 2]);
    if (hi < 0 || lo < 0) return false;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return true;
}

// Whether `inner` is `outer` or lies below it (both canonical), compared segment by segment.
bool inside(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}

ViewTarget refused(int status) {
  ViewTarget t;
  t.status = status;
  return t;
}

bool listed(const std::string& relative) {
  for (const std::string served : kServed) {
    if (served.back() == '/' ? relative.compare(0, served.size(), served) == 0 : relative == served) return true;
  }
  return false;
}

}  // namespace

ViewFiles::ViewFiles(const fs::path& viewer_dir, const fs::path& result_file)
    : viewer_(fs::canonical(viewer_dir)), result_(fs::canonical(result_file)) {}

ViewTarget ViewFiles::resolve(const std::string& target) const noexcept {
  try {
    if (target.size() > kMaxTargetChars) return refused(414);
    if (target.empty() || target[0] != '/') return refused(400);   // only origin-form targets ("/path")
    std::string path;
    if (!percentDecode(target.substr(0, target.find_first_of("?#")), path)) return refused(400);
    for (const char c : path)
      if (c == '\0' || c == '\\' || static_cast<unsigned char>(c) < 32 || c == 127) return refused(400);
    return resolveDecoded(path);
  } catch (...) {   // bad_alloc, a filesystem error: not served, and the server carries on
    return refused(404);
  }
}

ViewTarget ViewFiles::resolveDecoded(const std::string& path) const {
  ViewTarget served;
  served.status = 200;
  if (path == "/result.h5") {
    served.file = result_;
    return served;
  }
  const std::string relative = path == "/" ? std::string("index.html") : path.substr(1);
  // Segment rules first: "//etc/passwd" has an empty segment, and an absolute remainder would replace the
  // folder when joined; "..", "." and over-long names never name a served file.
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = relative.find('/', start);
    const std::string segment = relative.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (segment.empty() || segment == "." || segment == ".." || segment.size() > NAME_MAX) return refused(404);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (!listed(relative)) return refused(404);
  std::error_code ec;
  const fs::path file = fs::canonical(viewer_ / relative, ec);   // follows every link
  if (ec || !inside(file, viewer_) || !listed(file.lexically_relative(viewer_).generic_string())) return refused(404);
  if (!fs::is_regular_file(file, ec) || ec) return refused(404);
  served.file = file;
  served.content_type = contentType(file);
  return served;
}

}  // namespace icetank::cli
