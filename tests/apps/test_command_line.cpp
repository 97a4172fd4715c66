// The command line's help texts, typo suggestions and progress lines (apps/command_help.hpp,
// apps/progress_line.hpp; issue 17, item 6). Edit distances are checked against hand-counted edits.
#include "apps/command_help.hpp"
#include "apps/progress_line.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

using namespace icetank::cli;

namespace {
// What a ProgressLine wrote into a temporary file.
std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}
}  // namespace

TEST_CASE("edit distance counts insertions, deletions, substitutions and neighbour swaps", "[apps]") {
  CHECK(editDistance("", "") == 0);
  CHECK(editDistance("run", "") == 3);
  CHECK(editDistance("kitten", "sitting") == 3);       // k->s, e->i, +g
  CHECK(editDistance("rnu", "run") == 1);               // one swap of neighbours
  CHECK(editDistance("--thread", "--threads") == 1);    // one insertion
  CHECK(editDistance("ca", "abc") == 3);                // optimal string alignment: no edit of a swapped pair
  CHECK(editDistance("render", "render") == 0);
}

TEST_CASE("a typo is matched to the nearest name, an unrelated word to none", "[apps]") {
  std::vector<std::string> commands;
  for (const auto& h : commandHelps()) commands.emplace_back(h.name);
  CHECK(closestMatch("rnu", commands) == "run");
  CHECK(closestMatch("chek", commands) == "check");
  CHECK(closestMatch("swep", commands) == "sweep");
  CHECK(closestMatch("frobnicate", commands).empty());
  CHECK(closestMatch("x", commands).empty());
  const auto run_options = optionsInHelp(findCommandHelp("run")->text);
  CHECK(closestMatch("--thread", run_options) == "--threads");
  CHECK(closestMatch("--step", run_options) == "--steps");
  CHECK(closestMatch("--qiuet", run_options) == "--quiet");
  CHECK(closestMatch("--colour", optionsInHelp(findCommandHelp("render")->text)) == "--color");
  CHECK(closestMatch("--banana", run_options).empty());
}

TEST_CASE("the options of a help text are read off it, each once", "[apps]") {
  const auto o = optionsInHelp("usage: x [--threads N] [--out DIR]\n  --threads N  count\n  -h  help, not -5 or a-b\n");
  REQUIRE(o.size() == 3);
  CHECK(o[0] == "--threads");
  CHECK(o[1] == "--out");
  CHECK(o[2] == "-h");
  for (const auto& h : commandHelps()) {
    INFO(h.name);
    CHECK(std::string(h.text).rfind("usage: icetank ", 0) == 0);
    CHECK(findCommandHelp(h.name) == &h);
  }
}

TEST_CASE("progress to a file is one plain line per 10 % and no carriage return", "[apps]") {
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  ProgressLine p(f, false, 30.0);
  for (int done = 1; done <= 1000; ++done) p.update(done, 1000, 0.001 * done, {0.01 * done, 5, 2, 0});
  p.finish();
  const std::string s = contents(f);
  std::fclose(f);
  CHECK(s.find('\r') == std::string::npos);
  // 0 % (first step), 10 %, 20 %, ..., 100 %: 11 lines.
  CHECK(std::count(s.begin(), s.end(), '\n') == 11);
  CHECK(p.linesWritten() == 11);
  CHECK(s.find("100 %  t =   10.00 s") != std::string::npos);
}

TEST_CASE("a slow run to a file still gets a line every interval", "[apps]") {
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  ProgressLine p(f, false, 30.0);
  // 100 steps of 100 s of wall time each: every percent is more than 30 s after the last line.
  for (int done = 1; done <= 100; ++done) p.update(done, 100, 100.0 * done, {});
  p.finish();
  const std::string s = contents(f);
  std::fclose(f);
  CHECK(std::count(s.begin(), s.end(), '\n') == 100);
}

TEST_CASE("progress on a terminal rewrites one line and ends it once", "[apps]") {
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  ProgressLine p(f, true);
  for (int done = 1; done <= 500; ++done) p.update(done, 500, 0.001 * done, {});
  p.finish();
  const std::string s = contents(f);
  std::fclose(f);
  CHECK(std::count(s.begin(), s.end(), '\r') == 101);   // 0 % .. 100 %: each whole percent once
  CHECK(std::count(s.begin(), s.end(), '\n') == 1);
}

TEST_CASE("durations read as seconds, minutes or hours", "[apps]") {
  CHECK(formatDuration(42.4) == "42 s");
  CHECK(formatDuration(187) == "3 min 07 s");
  CHECK(formatDuration(7500) == "2 h 05 min");
}
