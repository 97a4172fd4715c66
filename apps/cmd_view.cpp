// icetank view RESULT.h5 [--port P] [--viewer-dir DIR] [--max-seconds S]
//
// Browser playback (issue 8): serves the viewer page of apps/viewer/ (three.js + h5wasm from its
// node_modules, installed once with `npm ci` there) and the result file on 127.0.0.1, and prints the address.
// What is served is decided by apps/view_files.hpp, how by apps/view_server.hpp. SIGINT and SIGTERM stop
// the server cleanly (exit 0), as does --max-seconds (for scripts and tests).
#include "apps/cli_values.hpp"
#include "apps/command_help.hpp"
#include "apps/commands.hpp"
#include "apps/view_files.hpp"
#include "apps/view_server.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace icetank::cli {

namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};   // lock-free, hence safe to set from a signal handler
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void onStopSignal(int) { g_stop = true; }

int usage(const std::string& problem) {
  std::cerr << "icetank view: " << problem << "\n" << findCommandHelp("view")->text;
  return 2;
}

// The viewer folder when --viewer-dir is not given: $ICETANK_VIEWER_DIR; else an installed page beside the
// binary (BINDIR/../share/icetank/viewer, found from /proc/self/exe, so any install prefix works); else the
// source tree's, for a binary run from its build folder (this file lives in apps/, the page in apps/viewer/).
fs::path defaultViewerDir() {
  if (const char* env = std::getenv("ICETANK_VIEWER_DIR")) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = (exe.parent_path() / ICETANK_VIEWER_RELATIVE_DIR).lexically_normal();
    if (fs::is_regular_file(installed / "index.html", ec)) return installed;
  }
  return fs::path(__FILE__).parent_path() / "viewer";
}

}  // namespace

int viewCommand(const Args& args) {
  std::string result;
  int port = 8080;
  double max_seconds = 0;
  fs::path viewer = defaultViewerDir();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--port") port = static_cast<int>(integerOption(a, optionValue(args, i), 0, 65535));
    else if (a == "--viewer-dir") viewer = optionValue(args, i);
    else if (a == "--max-seconds") max_seconds = numberOption(a, optionValue(args, i), 0, 1e9, true);
    else if (!a.empty() && a[0] == '-') throw UnknownOption(a);
    else if (result.empty()) result = a;
    else return usage("one result file only");
  }
  if (result.empty()) return usage("no result file given");
  std::error_code ec;
  if (!fs::is_regular_file(result, ec)) {
    std::cerr << "icetank view: no such file '" << result << "'\n";
    return 1;
  }
  if (!fs::is_regular_file(viewer / "index.html", ec)) {
    std::cerr << "icetank view: no viewer page in '" << viewer.string() << "' (give --viewer-dir)\n";
    return 1;
  }
  if (!fs::is_directory(viewer / "node_modules" / "three", ec) || !fs::is_directory(viewer / "node_modules" / "h5wasm", ec)) {
    std::cerr << "icetank view: three.js and h5wasm are missing: run `npm ci` in '" << viewer.string() << "'\n";
    return 1;
  }
  const ViewFiles files(viewer, result);

  std::string error;
  int bound_port = 0;
  const int srv = listenOnLoopback(port, &bound_port, &error);
  if (srv < 0) {
    std::cerr << "icetank view: " << error << " (try another --port)\n";
    return 1;
  }
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  std::cout << "icetank view: serving " << result << " at http://127.0.0.1:" << bound_port
            << "/  (Ctrl-C to stop)" << std::endl;
  serveViewFiles(srv, files, g_stop, max_seconds);
  std::cout << "icetank view: stopped" << std::endl;
  return 0;
}

}  // namespace icetank::cli
