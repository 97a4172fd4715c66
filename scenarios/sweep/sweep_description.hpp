#pragma once
// A sweep description (docs/sweep.md): the XML file that names a base scenario and the parameters to vary.
// Reading it checks everything that does not need the scenario itself (known elements, numbers where numbers
// are required, non-empty ranges with a step of the right sign, zip lengths, seed rule); sweep_plan checks the
// rest (paths and values against the scenario reader) before any run starts. Every problem is an InputError
// naming the sweep file and the element, e.g. "/sweep/parameter[2]/range@step".
#include <cstdint>
#include <string>
#include <vector>

namespace icetank {

// One value of a parameter: the text written into the scenario, and its number when it is one.
struct SweepValue {
  std::string text;       // written verbatim into the scenario XML (e.g. "0.7", "dense")
  double number = 0;      // parsed value; NaN-free only when numeric
  bool numeric = false;   // text parses completely as a finite number
};

struct SweepParameter {
  // Path: sets one scenario element/attribute; Free: a named value with no path that only feeds a Direction
  // parameter (the drift speed); Direction: writes x = s cos(angle), y = s sin(angle) of each target vector.
  enum class Kind { Path, Free, Direction } kind = Kind::Path;
  std::string name;                  // summary dataset / CSV column name (the path for Path parameters)
  std::string path;                  // Path: "scene/ice/thickness_m" or "scene/fluid/current_mps@x"
  std::vector<std::string> targets;  // Direction: vector elements, default current_mps and ice_initial_velocity_mps
  std::string speed_parameter;       // Direction: name of the Free parameter holding the speed [m/s]; "" : speed_mps
  double speed_mps = 0;              // Direction: fixed drift speed [m/s] when speed_parameter is ""
  std::vector<SweepValue> values;    // at least one; Direction: angles [deg] from +x, counter-clockwise
  std::string element;               // "/sweep/parameter[2]", for messages
};

struct SweepDescription {
  std::string file;                  // the sweep file as given ("" for text read from memory)
  std::string base;                  // <base> as written
  std::string base_path;             // resolved file path, or the built-in scenario's name
  bool base_builtin = false;         // base names a built-in scenario (scenarios/scene/builtin.hpp)
  std::vector<SweepParameter> parameters;   // document order; grid order: the first varies slowest
  enum class Combine { Grid, Zip } combine = Combine::Grid;
  // Scenario: every run keeps the scenario's seed; Fixed: all runs get `seed_base`; BasePlusIndex: run i
  // gets seed_base + i; PerRun: run i gets a well-mixed 64-bit seed derived from (seed_base, i).
  enum class SeedRule { Scenario, Fixed, PerRun, BasePlusIndex } seed_rule = SeedRule::Scenario;
  std::uint64_t seed_base = 1;       // <seed base="...">
  std::vector<std::string> seed_paths{"simulation/seed"};   // elements that receive the seed
  std::int64_t steps = -1;           // <steps>: time steps per run; -1 keeps the scenario's
  int threads_per_run = 1;           // <threads_per_run>: worker threads of each run
  double percentile = 95;            // <percentile>: load percentile of the summary, 0..100
};

// Reads and checks a sweep file. A relative <base> path is resolved against the sweep file's directory.
SweepDescription readSweepFile(const std::string& path);
// The same for XML in memory; `source_name` names it in messages, relative bases resolve against `base_dir`.
SweepDescription readSweepText(const std::string& xml, const std::string& source_name, const std::string& base_dir);

// Parses `text` as a finite number (the whole text, surrounding blanks allowed); false if it is not one.
bool parseSweepNumber(const std::string& text, double* value);
// Shortest text that reads back as exactly `value` (%.17g trimmed to the shortest round-trip form).
std::string formatSweepNumber(double value);

}  // namespace icetank
