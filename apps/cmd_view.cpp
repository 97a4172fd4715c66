// icetank view RESULT.h5 [--port P] [--viewer-dir DIR]
//
// Browser playback (issue 8): serves the viewer page of apps/viewer/ (three.js + h5wasm from its
// node_modules, installed once with `npm ci` there) and the result file on localhost, and prints the address.
// A deliberately tiny HTTP/1.0 server on POSIX sockets: GET only, one request per connection, bound to
// 127.0.0.1 only (nothing is reachable from other machines), paths confined to the viewer folder.
#include "apps/commands.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace icetank::cli {

namespace {

namespace fs = std::filesystem;

int usage(const std::string& problem) {
  std::cerr << "icetank view: " << problem << "\n"
            << "usage: icetank view RESULT.h5 [--port P] [--viewer-dir DIR]\n"
            << "  --port P          TCP port on 127.0.0.1 (default 8080; 0 picks a free one)\n"
            << "  --viewer-dir DIR  the viewer page folder (default: $ICETANK_VIEWER_DIR or the source tree's\n"
            << "                    apps/viewer); run `npm ci` there once to fetch three.js and h5wasm\n";
  return 2;
}

// The source tree's viewer folder: this file lives in apps/, the page in apps/viewer/.
fs::path defaultViewerDir() {
  if (const char* env = std::getenv("ICETANK_VIEWER_DIR")) return env;
  return fs::path(__FILE__).parent_path() / "viewer";
}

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

void sendAll(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, data, n, MSG_NOSIGNAL);
    if (w <= 0) {
      if (w < 0 && errno == EINTR) continue;
      return;   // the browser went away
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
}

void respond(int fd, int code, const char* reason, const char* type, const std::string& body) {
  std::ostringstream h;
  h << "HTTP/1.0 " << code << " " << reason << "\r\nContent-Type: " << type << "\r\nContent-Length: " << body.size()
    << "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
  const std::string head = h.str();
  sendAll(fd, head.data(), head.size());
  sendAll(fd, body.data(), body.size());
}

bool readFile(const fs::path& p, std::string& out) {
  std::ifstream f(p, std::ios::binary);
  if (!f) return false;
  std::ostringstream s;
  s << f.rdbuf();
  out = s.str();
  return true;
}

// Maps a URL path to a file: "/" the page, "/result.h5" the result, anything else under the viewer folder.
bool resolve(const std::string& url, const fs::path& viewer, const fs::path& result, fs::path& out) {
  std::string path = url.substr(0, url.find_first_of("?#"));
  if (path == "/" || path.empty()) path = "/index.html";
  if (path == "/result.h5") {
    out = result;
    return true;
  }
  if (path.find("..") != std::string::npos || path.find('\\') != std::string::npos) return false;
  out = viewer / path.substr(1);
  return fs::is_regular_file(out);
}

void serveOne(int fd, const fs::path& viewer, const fs::path& result) {
  std::string req;
  char buf[4096];
  while (req.find("\r\n\r\n") == std::string::npos && req.size() < 65536) {
    const ssize_t r = ::recv(fd, buf, sizeof buf, 0);
    if (r <= 0) return;
    req.append(buf, static_cast<std::size_t>(r));
  }
  std::istringstream line(req.substr(0, req.find("\r\n")));
  std::string method, url;
  line >> method >> url;
  if (method != "GET" && method != "HEAD") {
    respond(fd, 405, "Method Not Allowed", "text/plain", "GET only\n");
    return;
  }
  fs::path file;
  std::string body;
  if (!resolve(url, viewer, result, file) || !readFile(file, body)) {
    respond(fd, 404, "Not Found", "text/plain", "not found: " + url + "\n");
    return;
  }
  respond(fd, 200, "OK", contentType(file), method == "HEAD" ? std::string() : body);
}

}  // namespace

int viewCommand(const Args& args) {
  std::string result;
  long port = 8080;
  fs::path viewer = defaultViewerDir();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") return usage("browser playback of a result file"), 0;
    if (a == "--port" && i + 1 < args.size()) {
      char* end = nullptr;
      port = std::strtol(args[++i].c_str(), &end, 10);
      if (*end != '\0' || port < 0 || port > 65535) return usage("--port wants 0..65535, got '" + args[i] + "'");
    } else if (a == "--viewer-dir" && i + 1 < args.size()) {
      viewer = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option or missing value: '" + a + "'");
    } else if (result.empty()) {
      result = a;
    } else {
      return usage("one result file only");
    }
  }
  if (result.empty()) return usage("no result file given");
  if (!fs::is_regular_file(result)) {
    std::cerr << "icetank view: no such file '" << result << "'\n";
    return 1;
  }
  if (!fs::is_regular_file(viewer / "index.html")) {
    std::cerr << "icetank view: no viewer page in '" << viewer.string() << "' (give --viewer-dir)\n";
    return 1;
  }
  if (!fs::is_directory(viewer / "node_modules" / "three") || !fs::is_directory(viewer / "node_modules" / "h5wasm")) {
    std::cerr << "icetank view: three.js and h5wasm are missing: run `npm ci` in '" << viewer.string() << "'\n";
    return 1;
  }

  const int srv = ::socket(AF_INET, SOCK_STREAM, 0);
  if (srv < 0) {
    std::cerr << "icetank view: socket: " << std::strerror(errno) << "\n";
    return 1;
  }
  const int one = 1;
  ::setsockopt(srv, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);   // localhost only
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(srv, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(srv, 16) != 0) {
    std::cerr << "icetank view: cannot listen on 127.0.0.1:" << port << ": " << std::strerror(errno)
              << " (try another --port)\n";
    ::close(srv);
    return 1;
  }
  socklen_t len = sizeof addr;
  ::getsockname(srv, reinterpret_cast<sockaddr*>(&addr), &len);
  std::cout << "icetank view: serving " << result << " at http://127.0.0.1:" << ntohs(addr.sin_port)
            << "/  (Ctrl-C to stop)" << std::endl;
  const fs::path result_path = fs::absolute(result);
  for (;;) {
    const int fd = ::accept(srv, nullptr, nullptr);
    if (fd < 0) {
      if (errno == EINTR) continue;
      std::cerr << "icetank view: accept: " << std::strerror(errno) << "\n";
      break;
    }
    serveOne(fd, viewer, result_path);
    ::close(fd);
  }
  ::close(srv);
  return 1;
}

}  // namespace icetank::cli
