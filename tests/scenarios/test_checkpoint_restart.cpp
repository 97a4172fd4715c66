// Checkpoint and restart (issue 16): a run stopped after a checkpoint and continued from it ends with the
// same state bits as the run that was never stopped (the oracle), at the other thread count too, and its
// result file holds every step exactly once with the same values; checkpoints that do not belong to the
// scenario, the build or the format, or are damaged, are refused with a message naming the file.
#include <catch2/catch.hpp>

#include "io/checkpoint_file.hpp"
#include "io/hdf5_file.hpp"
#include "kernels/types/input_error.hpp"
#include "io/scenario_reader.hpp"
#include "kernels/runtime.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/step/simulation.hpp"
#include "scenarios/step/simulation_checkpoint.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

using namespace icetank;
namespace fs = std::filesystem;

namespace {

fs::path scratchRoot() { return fs::temp_directory_path() / ("icetank_test_checkpoint_" + std::to_string(::getpid())); }

// Removes the scratch folders when the suite ends.
struct ScratchCleanup {
  ~ScratchCleanup() {
    std::error_code ec;
    fs::remove_all(scratchRoot(), ec);
  }
} g_cleanup;

fs::path scratch(const std::string& name) {
  const fs::path dir = scratchRoot() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Scenario builtinWith(const std::string& name, const std::vector<ScenarioOverride>& overrides) {
  return readScenarioText(findBuiltinScenario(name)->xml, "builtin:" + name, ".", overrides);
}

SimulationOptions into(const fs::path& dir, std::int64_t steps) {
  SimulationOptions o;
  o.output_directory = dir.string();
  o.steps = steps;
  o.checkpoint_interval_wall_s = 0;   // only the checkpoints the test asks for
  return o;
}

struct RunEnd {
  std::uint64_t hash = 0;
  std::int64_t fractures = 0;
};

RunEnd runWhole(const Scenario& sc, const fs::path& dir, std::int64_t steps) {
  Simulation sim(sc, into(dir, steps));
  sim.run();
  sim.finish();
  return {sim.stateHash(), static_cast<std::int64_t>(sim.fractureEvents().size())};
}

// Runs to `checkpoint_step`, checkpoints, runs `lost_steps` more (written to the files, as a killed run
// would have written them) and stops; then continues from the checkpoint on `restart_threads` threads.
RunEnd runInterrupted(const Scenario& sc, const fs::path& dir, std::int64_t steps, std::int64_t checkpoint_step,
                      std::int64_t lost_steps, int restart_threads, std::int64_t* fractures_before = nullptr) {
  std::string checkpoint_path;
  {
    Simulation sim(sc, into(dir, steps));
    while (sim.stepsDone() < checkpoint_step) sim.step();
    if (fractures_before) *fractures_before = static_cast<std::int64_t>(sim.fractureEvents().size());
    std::string why;
    REQUIRE(sim.writeCheckpoint(&why));
    CHECK(why.empty());
    checkpoint_path = sim.checkpointPath();
    for (std::int64_t k = 0; k < lost_steps; ++k) sim.step();
  }   // the destructor ends the files like a stopped run ("aborted at step ...")
  Runtime& rt = *Runtime::instance();
  const int threads_before = rt.threads();
  rt.setThreads(restart_threads);
  SimulationOptions o = into(dir, -1);   // the checkpointed run's step count
  o.output_directory = "";               // and its folder
  o.restart = std::make_shared<const Checkpoint>(readCheckpointFile(checkpoint_path));
  o.restart_path = checkpoint_path;
  Simulation sim(checkpointScenario(*o.restart, checkpoint_path), o);
  CHECK(sim.stepsDone() == checkpoint_step);
  CHECK(sim.stepsTotal() == steps);
  sim.run();
  sim.finish();
  rt.setThreads(threads_before);
  return {sim.stateHash(), static_cast<std::int64_t>(sim.fractureEvents().size())};
}

// The two result files agree in every per-step series, bit for bit, and in the fracture events.
void checkSameResults(const fs::path& a_dir, const fs::path& b_dir, std::int64_t steps) {
  const Hdf5File a((a_dir / "result.h5").string(), Hdf5File::Mode::ReadOnly);
  const Hdf5File b((b_dir / "result.h5").string(), Hdf5File::Mode::ReadOnly);
  const std::vector<std::int64_t> step = b.read<std::int64_t>("/timeseries/step");
  REQUIRE(step.size() == static_cast<std::size_t>(steps));
  for (std::size_t k = 0; k < step.size(); ++k) REQUIRE(step[k] == static_cast<std::int64_t>(k + 1));   // once each
  for (const char* group : {"/timeseries", "/counters", "/events/fracture", "/vessel_contacts"})
    for (const std::string& name : a.exists(group) ? a.listGroup(group) : std::vector<std::string>{}) {
      INFO(group << "/" << name);
      CHECK(a.read<double>(std::string(group) + "/" + name) == b.read<double>(std::string(group) + "/" + name));
    }
  CHECK(a.exists("/vessel_contacts") == b.exists("/vessel_contacts"));
  CHECK(a.listGroup("/snapshots") == b.listGroup("/snapshots"));
  CHECK(a.stringAttribute("/summary", "status") == "completed");
  CHECK(b.stringAttribute("/summary", "status") == "completed");
  CHECK(b.intAttribute("/", "restarts") == 1);
  // The CSV too: the restart dropped the rows written after the checkpoint and appended the rest.
  std::ifstream ca(a_dir / "timeseries.csv"), cb(b_dir / "timeseries.csv");
  const std::string ta((std::istreambuf_iterator<char>(ca)), {}), tb((std::istreambuf_iterator<char>(cb)), {});
  CHECK(ta == tb);
}

int otherThreadCount() { return Runtime::instance()->threads() == 1 ? 2 : 1; }

// The whole run against one stopped after `checkpoint_step` (with `lost_steps` written after it) and restarted
// at the other thread count: there must be fractures on both sides of the checkpoint, and the same end.
void checkRestartEqualsWhole(const Scenario& sc, const std::string& name, std::int64_t steps,
                             std::int64_t checkpoint_step, std::int64_t lost_steps) {
  const fs::path whole = scratch(name + "_whole"), cut = scratch(name + "_cut");
  const RunEnd a = runWhole(sc, whole, steps);
  std::int64_t fractures_before = 0;
  const RunEnd b = runInterrupted(sc, cut, steps, checkpoint_step, lost_steps, otherThreadCount(), &fractures_before);
  CHECK(fractures_before > 0);
  CHECK(a.fractures > fractures_before);
  CHECK(b.hash == a.hash);
  checkSameResults(whole, cut, steps);
}

std::vector<unsigned char> fileBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void writeBytes(const fs::path& p, const std::vector<unsigned char>& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::string refusal(const fs::path& checkpoint) {
  try {
    (void)readCheckpointFile(checkpoint.string());
  } catch (const InputError& e) {
    CHECK(e.file() == checkpoint.string());
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("towing with fracture: checkpoint, stop and restart end in the uninterrupted run's bits",
          "[scenarios][checkpoint]") {
  // The default towing test with fracture: the first fracture comes at step 210, the next at 265, so the
  // checkpoint at 240 has broken floes (new ids, generations) behind it and fractures ahead of it.
  // Every step's vessel contacts on (the bow meets the ice at step 200): their rows are cut back too.
  // (As an override: a restart reads the scenario from the checkpoint's XML.)
  const Scenario sc = builtinWith("default", {{"output/vessel_contacts_every_step", "true"}});
  REQUIRE(sc.output.vessel_contacts_every_step);
  checkRestartEqualsWhole(sc, "default", 320, 240, 37);
}

TEST_CASE("DP in breaking ice: the controller and the fractures continue exactly after a restart",
          "[scenarios][checkpoint]") {
  // dp_fullscale with the ice edge 11 m from the hull, drifting at 2 m/s, and weak enough to break at once:
  // first contact at step 184, fractures at steps 238, 245, 253, ...
  const Scenario sc = builtinWith("dp_fullscale", {{"scene/ice/flexural_strength_Pa", "20000"},
                                                   {"scene/ice/compressive_strength_Pa", "60000"},
                                                   {"scene/ice_field/x_max_m", "575"},
                                                   {"scene/fluid/current_mps@x", "2"},
                                                   {"scene/fluid/ice_initial_velocity_mps@x", "2"},
                                                   {"output/snapshot_interval_steps", "25"}});
  REQUIRE(sc.scene.type.kind == SimulationType::Kind::Dp);
  checkRestartEqualsWhole(sc, "dp", 320, 242, 51);
}

TEST_CASE("a checkpoint restarts only the scenario, build and format it was written for",
          "[scenarios][checkpoint]") {
  const Scenario sc = loadScenario("default");
  const fs::path dir = scratch("refusals");
  std::string path;
  {
    Simulation sim(sc, into(dir, 40));
    for (int k = 0; k < 20; ++k) sim.step();
    REQUIRE(sim.writeCheckpoint());
    path = sim.checkpointPath();
  }
  const Checkpoint good = readCheckpointFile(path);
  CHECK(good.header.step == 20);

  SECTION("another scenario (another seed) is refused at set-up") {
    const Scenario other = builtinWith("default", {{"simulation/seed", "8"}});
    SimulationOptions o = into(dir, -1);
    o.restart = std::make_shared<const Checkpoint>(good);
    o.restart_path = path;
    try {
      Simulation sim(other, o);
      FAIL("restarted another scenario");
    } catch (const InputError& e) {
      CHECK(e.file() == path);
      CHECK_THAT(e.what(), Catch::Contains("another scenario"));
    }
  }
  SECTION("another build is refused") {
    CheckpointHeader h = good.header;
    h.build_id = "icetank 0.0.1 Debug GNU 1.0";
    const fs::path p = dir / "other_build.ckpt";
    writeCheckpointFile(p.string(), h, good.payload);
    CHECK_THAT(refusal(p), Catch::Contains("written by 'icetank 0.0.1 Debug GNU 1.0'"));
  }
  SECTION("another format version is refused") {
    std::vector<unsigned char> bytes = fileBytes(path);
    bytes[13] = 99;   // the uint32 after the 13-byte magic
    const fs::path p = dir / "other_version.ckpt";
    writeBytes(p, bytes);
    CHECK_THAT(refusal(p), Catch::Contains("format version 99"));
  }
  SECTION("one changed byte anywhere in the state is refused as corrupt") {
    std::vector<unsigned char> bytes = fileBytes(path);
    for (const std::size_t at : {bytes.size() / 3, bytes.size() / 2, bytes.size() - 20}) {
      std::vector<unsigned char> bad = bytes;
      bad[at] ^= 0x10;
      const fs::path p = dir / "corrupt.ckpt";
      writeBytes(p, bad);
      CHECK_THAT(refusal(p), Catch::Contains("corrupt"));
    }
  }
  SECTION("a truncated checkpoint is refused") {
    const std::vector<unsigned char> bytes = fileBytes(path);
    for (const std::size_t keep : {std::size_t(0), std::size_t(10), std::size_t(30), bytes.size() / 2, bytes.size() - 1}) {
      const fs::path p = dir / "truncated.ckpt";
      writeBytes(p, std::vector<unsigned char>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(keep)));
      const std::string why = refusal(p);
      INFO(keep << " bytes: " << why);
      CHECK((why.find("truncated") != std::string::npos || why.find("not an icetank checkpoint") != std::string::npos ||
             why.find("empty") != std::string::npos));
    }
  }
  SECTION("a file that is no checkpoint is refused") {
    CHECK_THAT(refusal(dir / "result.h5"), Catch::Contains("not an icetank checkpoint"));
    CHECK_THAT(refusal(dir / "missing.ckpt"), Catch::Contains("missing.ckpt"));
  }
  SECTION("a checkpoint whose result file is gone is refused, not written anew") {
    fs::remove(dir / "result.h5");
    SimulationOptions o = into(dir, -1);
    o.restart = std::make_shared<const Checkpoint>(good);
    o.restart_path = path;
    CHECK_THROWS_AS(Simulation(checkpointScenario(good, path), o), InputError);
  }
}

TEST_CASE("a checkpoint is written atomically: the previous one survives a failed write", "[scenarios][checkpoint]") {
  const Scenario sc = loadScenario("default");
  const fs::path dir = scratch("atomic");
  Simulation sim(sc, into(dir, 30));
  for (int k = 0; k < 10; ++k) sim.step();
  REQUIRE(sim.writeCheckpoint());
  const std::vector<unsigned char> first = fileBytes(sim.checkpointPath());
  // The temporary file's name is taken by a folder: the write fails, the checkpoint stays as it was.
  fs::create_directories(sim.checkpointPath() + ".tmp");
  for (int k = 0; k < 10; ++k) sim.step();
  std::string why;
  CHECK_FALSE(sim.writeCheckpoint(&why));
  CHECK_THAT(why, Catch::Contains(".tmp"));
  CHECK(fileBytes(sim.checkpointPath()) == first);
  CHECK(readCheckpointFile(sim.checkpointPath()).header.step == 10);
}
