// CSV output of Metrikin Sec. 6.1: header with channel names and units, fixed-point digits, channel groups.
#include <catch2/catch.hpp>

#include "io/csv_writer.hpp"
#include "kernels/types/input_error.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace icetank;

namespace {

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("icetank_test_csv_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::vector<std::string> lines(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(f, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

// Removes this process's temporary files when the suite ends (a forked child leaves by _Exit, not here).
struct TempCleanup {
  ~TempCleanup() {
    std::error_code ec;
    std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("icetank_test_csv_" + std::to_string(::getpid())), ec);
  }
} temp_cleanup;

}  // namespace

TEST_CASE("the CSV header names each component of the selected channels with its unit", "[io][csv]") {
  const std::string path = tempPath("pose.csv");
  {
    CsvWriter w(path, 4, {"pose"});
    CHECK(w.header().size() == 8);
  }
  const auto l = lines(path);
  REQUIRE(l.size() == 1);
  CHECK(l[0] == "time [s],step [-],position_x [m],position_y [m],position_z [m],"
                "attitude_roll [rad],attitude_pitch [rad],attitude_yaw [rad]");
}

TEST_CASE("CSV values are fixed-point with exactly the requested digits after the decimal point", "[io][csv]") {
  const std::string path = tempPath("digits.csv");
  {
    CsvWriter w(path, 3, {"pose"});
    StepRecord r;
    r.time_s = 0.1;
    r.step = 42;
    r.position_m = {1.23456, -0.0004, 12345.5};
    r.rpy_rad = {1e-7, 2.0, -3.14159};
    w.writeRow(r);
  }
  const auto l = lines(path);
  REQUIRE(l.size() == 2);
  // Oracle: the values rounded by hand to three decimals, no exponent notation.
  CHECK(l[1] == "0.100,42,1.235,-0.000,12345.500,0.000,2.000,-3.142");
}

TEST_CASE("an empty channel list writes every channel group in the order of Sec. 6.1", "[io][csv]") {
  const std::string path = tempPath("all.csv");
  CsvWriter w(path, 6, {});
  CHECK(w.header().size() == 2 + 3 * kCsvColumns.size());
  CHECK(w.header()[2] == "contact_force_x [N]");
  CHECK(w.header().back() == "attitude_rate_yaw [rad/s]");
  CHECK(csvChannelGroups() == std::vector<std::string>{"contact_load", "joint_load", "hull_load", "thrust", "mooring",
                                                       "pose", "velocity", "rpy_rates"});
}

TEST_CASE("the joint-load and hull-load channels carry the two torque conventions", "[io][csv]") {
  const std::string path = tempPath("torques.csv");
  {
    CsvWriter w(path, 2, {"hull_load", "joint_load"});   // selection order does not matter: column order does
    StepRecord r;
    r.joint_force_N = {1, 2, 3};
    r.joint_torque_Nm = {4, 5, 6};
    r.hull_torque_Nm = {7, 8, 9};
    w.writeRow(r);
  }
  const auto l = lines(path);
  REQUIRE(l.size() == 2);
  const auto head = split(l[0]), row = split(l[1]);
  REQUIRE(head.size() == 14);
  CHECK(head[2] == "joint_force_x [N]");
  CHECK(head[8] == "hull_force_x [N]");
  CHECK(row == std::vector<std::string>{"0.00", "0", "1.00", "2.00", "3.00", "4.00", "5.00", "6.00",
                                        "1.00", "2.00", "3.00", "7.00", "8.00", "9.00"});
}

TEST_CASE("seventeen digits reproduce a double of order one exactly when read back", "[io][csv]") {
  const std::string path = tempPath("exact.csv");
  const double values[3] = {0.1234567890123456789, 3.141592653589793, 987.65432109876543};
  {
    CsvWriter w(path, 17, {"mooring"});
    StepRecord r;
    r.mooring_force_N = {values[0], values[1], values[2]};
    w.writeRow(r);
  }
  const auto row = split(lines(path).at(1));
  REQUIRE(row.size() == 5);
  for (int k = 0; k < 3; ++k) CHECK(std::strtod(row[2 + k].c_str(), nullptr) == values[k]);
}

TEST_CASE("an unknown channel name is rejected with an InputError naming the element and the choices",
          "[io][csv]") {
  try {
    CsvWriter w(tempPath("bad.csv"), 6, {"pose", "thrusters"}, "case.xml");
    FAIL("no InputError");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("case.xml") != std::string::npos);
    CHECK(m.find("/scenario/output/channels") != std::string::npos);
    CHECK(m.find("'thrusters'") != std::string::npos);
    CHECK(m.find("thrust") != std::string::npos);
  }
}

TEST_CASE("digits outside 0..17 and an unwritable path give InputError, not a crash", "[io][csv]") {
  CHECK_THROWS_AS(CsvWriter(tempPath("d.csv"), -1, {}), InputError);
  CHECK_THROWS_AS(CsvWriter(tempPath("d.csv"), 18, {}), InputError);
  CHECK_THROWS_AS(CsvWriter("/nonexistent-dir/for/sure/t.csv", 6, {}), InputError);
}
