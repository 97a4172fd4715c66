// The HTTP server of `icetank view` (apps/view_server.hpp), on POSIX sockets.
#include "apps/view_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

namespace icetank::cli {

namespace {

using Clock = std::chrono::steady_clock;
using Limits = ViewServerLimits;

const char* reasonPhrase(int code) {
  switch (code) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 403: return "Forbidden";
    case 405: return "Method Not Allowed";
    case 408: return "Request Timeout";
    case 414: return "URI Too Long";
    case 431: return "Request Header Fields Too Large";
    default: return "Internal Server Error";
  }
}

// False when the client went away or stopped reading for kSendTimeout_s.
bool sendAll(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, data, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

std::string header(int code, const char* type, std::uint64_t length, const char* extra = "") {
  std::ostringstream h;
  h << "HTTP/1.0 " << code << " " << reasonPhrase(code) << "\r\nContent-Type: " << type
    << "\r\nContent-Length: " << length << "\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n"
    << extra << "Connection: close\r\n\r\n";
  return h.str();
}

void respondError(int fd, int code, bool head) {
  const std::string body = std::to_string(code) + " " + reasonPhrase(code) + "\n";
  const std::string h = header(code, "text/plain; charset=utf-8", body.size(), code == 405 ? "Allow: GET, HEAD\r\n" : "");
  if (sendAll(fd, h.data(), h.size()) && !head) sendAll(fd, body.data(), body.size());
}

// Streams `file` (already resolved by ViewFiles). The final component is opened without following a link,
// in case one was put there after resolving.
void respondFile(int fd, const ViewTarget& t, bool head) {
  const int in = ::open(t.file.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  struct stat st {};
  if (in < 0 || ::fstat(in, &st) != 0 || !S_ISREG(st.st_mode)) {
    if (in >= 0) ::close(in);
    respondError(fd, 404, head);
    return;
  }
  const std::string h = header(200, t.content_type, static_cast<std::uint64_t>(st.st_size));
  if (sendAll(fd, h.data(), h.size()) && !head) {
    char buf[65536];
    for (;;) {
      const ssize_t r = ::read(in, buf, sizeof buf);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0 || !sendAll(fd, buf, static_cast<std::size_t>(r))) break;
    }
  }
  ::close(in);
}

enum class Received { Complete, TooLarge, TimedOut, Closed };

// The request header (through the blank line), within the size and time limits.
Received receiveHeader(int fd, std::string& request) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(Limits::kReceiveTimeout_s);
  char buf[4096];
  for (;;) {
    const auto left_ms = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left_ms <= 0) return Received::TimedOut;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left_ms));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return Received::Closed;
    if (ready == 0) return Received::TimedOut;
    const ssize_t r = ::recv(fd, buf, sizeof buf, 0);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return Received::Closed;
    const std::size_t from = request.size() >= 3 ? request.size() - 3 : 0;
    request.append(buf, static_cast<std::size_t>(r));
    const std::size_t end = request.find("\r\n\r\n", from);
    if (end != std::string::npos && end + 4 <= Limits::kMaxHeaderBytes) return Received::Complete;
    if (request.size() >= Limits::kMaxHeaderBytes) return Received::TooLarge;
  }
}

// A browser names the server it thinks it talks to in Host. Anything but this loopback address and port means
// a page of another site reached us through DNS rebinding (evil.example resolving to 127.0.0.1), and must not
// read the result. A request without Host (HTTP/1.0 tools) is let through.
bool hostAllowed(const std::string& request, int port) {
  const std::string p = ":" + std::to_string(port);
  const std::string header = request.substr(0, request.find("\r\n\r\n") + 2);   // the lines, no body
  for (std::size_t at = header.find("\r\n"); at != std::string::npos && at + 2 < header.size();) {
    const std::size_t next = header.find("\r\n", at + 2);
    const std::string line = header.substr(at + 2, next == std::string::npos ? std::string::npos : next - at - 2);
    at = next;
    if (line.size() < 5 || strncasecmp(line.c_str(), "host:", 5) != 0) continue;
    std::string host = line.substr(5);
    host.erase(0, host.find_first_not_of(" \t"));
    host.erase(host.find_last_not_of(" \t") + 1);
    return host == "127.0.0.1" + p || strcasecmp(host.c_str(), ("localhost" + p).c_str()) == 0;
  }
  return true;
}

void serveConnection(int fd, const ViewFiles& files, int port) {
  std::string request;
  switch (receiveHeader(fd, request)) {
    case Received::Closed: return;
    case Received::TimedOut: return respondError(fd, 408, false);
    case Received::TooLarge: return respondError(fd, 431, false);
    case Received::Complete: break;
  }
  // Request line: METHOD SP TARGET SP HTTP/x.y, single spaces (RFC 9112 Sec. 3).
  const std::string line = request.substr(0, request.find("\r\n"));
  const std::size_t sp1 = line.find(' '), sp2 = sp1 == std::string::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string::npos || line.find(' ', sp2 + 1) != std::string::npos ||
      line.compare(sp2 + 1, 5, "HTTP/") != 0)
    return respondError(fd, 400, false);
  const std::string method = line.substr(0, sp1), target = line.substr(sp1 + 1, sp2 - sp1 - 1);
  const bool head = method == "HEAD";
  if (method != "GET" && !head) return respondError(fd, 405, false);
  if (!hostAllowed(request, port)) return respondError(fd, 403, head);
  const ViewTarget t = files.resolve(target);
  if (t.status != 200) return respondError(fd, t.status, head);
  respondFile(fd, t, head);
}

// Connections in flight, shared with the connection threads (which may outlive a stopping server loop).
struct Slots {
  std::mutex mutex;
  std::condition_variable freed;
  int active = 0;
};

void setTimeout(int fd, int option, double seconds) {
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(seconds);
  tv.tv_usec = static_cast<suseconds_t>((seconds - static_cast<double>(tv.tv_sec)) * 1e6);
  ::setsockopt(fd, SOL_SOCKET, option, &tv, sizeof tv);
}

}  // namespace

int listenOnLoopback(int port, int* bound_port, std::string* error) {
  const int srv = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (srv < 0) {
    *error = std::string("socket: ") + std::strerror(errno);
    return -1;
  }
  const int one = 1;
  ::setsockopt(srv, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);   // localhost only
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  // A deep queue: clients beyond kMaxConnections wait there instead of being refused.
  if (::bind(srv, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(srv, 512) != 0) {
    *error = "cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno);
    ::close(srv);
    return -1;
  }
  socklen_t len = sizeof addr;
  ::getsockname(srv, reinterpret_cast<sockaddr*>(&addr), &len);
  *bound_port = ntohs(addr.sin_port);
  return srv;
}

void serveViewFiles(int listen_fd, const ViewFiles& files, const std::atomic<bool>& stop, double max_seconds) {
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  ::getsockname(listen_fd, reinterpret_cast<sockaddr*>(&addr), &len);
  const int port = ntohs(addr.sin_port);
  const auto slots = std::make_shared<Slots>();
  const auto shared_files = std::make_shared<const ViewFiles>(files);   // outlives this function if need be
  const auto start = Clock::now();
  auto stopping = [&] {
    return stop.load() || (max_seconds > 0 && std::chrono::duration<double>(Clock::now() - start).count() >= max_seconds);
  };
  const auto poll_period = std::chrono::milliseconds(100);   // how soon a stop request is noticed
  while (!stopping()) {
    {
      std::unique_lock<std::mutex> lock(slots->mutex);
      if (!slots->freed.wait_for(lock, poll_period, [&] { return slots->active < Limits::kMaxConnections; })) continue;
    }
    pollfd p{listen_fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(poll_period.count())) <= 0) continue;
    const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EMFILE || errno == ENFILE || errno == ENOMEM || errno == ENOBUFS)
        std::this_thread::sleep_for(poll_period);   // out of descriptors: let connections finish
      continue;
    }
    setTimeout(fd, SO_SNDTIMEO, Limits::kSendTimeout_s);
    {
      std::lock_guard<std::mutex> lock(slots->mutex);
      ++slots->active;
    }
    try {
      std::thread([fd, port, slots, shared_files] {
        try {
          serveConnection(fd, *shared_files, port);
        } catch (const std::exception& e) {
          std::cerr << "icetank view: request failed: " << e.what() << "\n";
        } catch (...) {
          std::cerr << "icetank view: request failed\n";
        }
        ::close(fd);
        std::lock_guard<std::mutex> lock(slots->mutex);
        --slots->active;
        slots->freed.notify_all();
      }).detach();
    } catch (const std::exception&) {   // no thread to be had: this client is dropped, the server goes on
      ::close(fd);
      std::lock_guard<std::mutex> lock(slots->mutex);
      --slots->active;
    }
  }
  ::close(listen_fd);
  // Requests in flight finish within the receive timeout; wait for them a little, not for stalled readers.
  std::unique_lock<std::mutex> lock(slots->mutex);
  slots->freed.wait_for(lock, std::chrono::seconds(2), [&] { return slots->active == 0; });
}

}  // namespace icetank::cli
