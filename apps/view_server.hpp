#pragma once
// The HTTP server of `icetank view` (issue 15): small, local and hard to knock over.
//
// - bound to 127.0.0.1 only: nothing is reachable from other machines;
// - one thread per connection, at most kMaxConnections at once; further clients wait in the listen queue, so
//   one client that never finishes its request holds one slot for at most the receive timeout, not the server;
// - a request header of at most kMaxHeaderBytes (431 beyond), received within kReceiveTimeout_s (408 after);
// - GET and HEAD only (405 otherwise), one request per connection (HTTP/1.0 style, "Connection: close");
// - a Host header other than 127.0.0.1:PORT or localhost:PORT gets 403 (DNS rebinding: a foreign web page
//   must not read the result through the user's browser);
// - every request is answered or closed inside its own try block: no request can end the server.
// Files are chosen by ViewFiles (apps/view_files.hpp) and streamed, never read whole into memory.
#include "apps/view_files.hpp"

#include <atomic>
#include <string>

namespace icetank::cli {

struct ViewServerLimits {
  static constexpr int kMaxConnections = 64;
  static constexpr std::size_t kMaxHeaderBytes = 8192;
  static constexpr double kReceiveTimeout_s = 5.0;
  static constexpr double kSendTimeout_s = 10.0;   // per send call: a client that stops reading is dropped
};

// A listening TCP socket on 127.0.0.1:port (0: a free port). Returns the socket and sets *bound_port, or
// returns -1 and sets *error.
int listenOnLoopback(int port, int* bound_port, std::string* error);

// Serves `files` on `listen_fd` until *stop becomes true or max_seconds have passed (<= 0: no limit), then
// waits briefly for the requests in flight and closes the socket.
void serveViewFiles(int listen_fd, const ViewFiles& files, const std::atomic<bool>& stop, double max_seconds);

}  // namespace icetank::cli
