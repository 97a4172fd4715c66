// Froude scaling of a result file (io/froude_scaling.hpp; issue 17, item 5). Oracle: a 1:40 example worked
// by hand (lambda = 40, fresh tank water 1000 kg/m^3, sea water 1025 kg/m^3, r = 1.025), and the round trip
// model -> full -> model, which must give back every number of every dataset.
#include <catch2/catch.hpp>

#include "io/froude_scaling.hpp"
#include "io/hdf5_file.hpp"
#include "kernels/types/input_error.hpp"
#include "io/result_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>

using namespace icetank;
using Catch::Matchers::WithinRel;

namespace {

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("icetank_test_froude_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// A model-scale result: one step with round numbers, one snapshot of two floes, a summary.
std::string modelResult(const std::string& dir) {
  Scenario sc;
  sc.source_path = "froude.xml";
  sc.simulation.time_step_s = 0.01;
  sc.output.snapshot_interval_steps = 1;
  sc.scene.fluid.density_kgpm3 = 1000;
  sc.scene.full_scale.lambda = 40;
  sc.scene.full_scale.water_density_kgpm3 = 1025;
  sc.scene.type.kind = SimulationType::Kind::Towing;
  sc.scene.type.towing.speed_mps = 0.3;
  sc.scene.type.towing.distance_m = 8;
  sc.scene.type.towing.stop_time_s = 2;
  StepRecord r;
  r.step = 100;
  r.time_s = 1.0;
  r.contact_force_N = {10, -4, 0};
  r.contact_torque_Nm = {2, 0, 0};
  r.position_m = {5.7, 0, 0};
  r.velocity_mps = {0.3, 0, 0};
  r.rpy_rad = {0.1, 0, 0};
  r.angular_velocity_radps = {0, 0, 0.2};
  r.kinetic_energy_J = 1;
  r.stage_time_s[kStageBroadPhase] = 0.004;   // wall clock: stays
  World w;
  FloeSpec f;
  f.outline_world_m = {{1, 0}, {2, 0}, {2, 1}, {1, 1}};
  f.thickness_m = 0.0375;
  w.floes.append({f}, 0.0);
  w.time_s = 1.0;
  w.step = 100;
  ResultWriter writer(sc, dir, 1);
  writer.writeStep(r);
  writer.writeSnapshot(w);
  RunSummary sum;
  sum.steps = 100;
  sum.simulated_time_s = 1.0;
  sum.wall_time_s = 3.0;
  writer.writeSummary(sum);
  writer.close();
  return dir + "/result.h5";
}

double at(const Hdf5File& h, const std::string& path, std::size_t i) { return h.read<double>(path).at(i); }

// Calls f(path) for every dataset of the file.
void forEachDataset(const Hdf5File& h, const std::string& group, const std::function<void(const std::string&)>& f) {
  for (const std::string& name : h.listGroup(group)) {
    const std::string p = (group == "/" ? "" : group) + "/" + name;
    if (h.isDataset(p)) f(p);
    else forEachDataset(h, p, f);
  }
}

}  // namespace

TEST_CASE("the Froude factors are the powers of lambda and the density ratio", "[io][froude]") {
  const FroudeScale s{40, 1.025};
  CHECK_THAT(*froudeFactor("m", s), WithinRel(40.0, 1e-15));
  CHECK_THAT(*froudeFactor("s", s), WithinRel(6.324555320336759, 1e-15));     // sqrt(40)
  CHECK_THAT(*froudeFactor("m/s", s), WithinRel(6.324555320336759, 1e-15));
  CHECK_THAT(*froudeFactor("N", s), WithinRel(65600.0, 1e-15));               // 64000 * 1.025
  CHECK_THAT(*froudeFactor("N m", s), WithinRel(2624000.0, 1e-15));           // 2560000 * 1.025
  CHECK_THAT(*froudeFactor("rad/s", s), WithinRel(0.15811388300841897, 1e-15));   // 1 / sqrt(40)
  CHECK(*froudeFactor("m/s^2", s) == 1.0);
  CHECK(*froudeFactor("rad", s) == 1.0);
  CHECK_FALSE(froudeFactor("furlong", s));
  CHECK(unitsOfAttributeName("braking_start_time_s") == "s");
  CHECK(unitsOfAttributeName("length_m") == "m");
  CHECK(unitsOfAttributeName("solver_reference_speed_mps") == "m/s");
  CHECK(unitsOfAttributeName("realtime_ratio").empty());
}

TEST_CASE("a 1:40 model result converts to full scale as worked by hand", "[io][froude]") {
  const std::string dir = tempDir("full");
  const std::string model = modelResult(dir), full = dir + "/full.h5";
  const ScaleReport rep = scaleResultFile(model, full, ScaleTarget::Full);
  CHECK(rep.scale.lambda == 40);
  CHECK_THAT(rep.scale.density_ratio, WithinRel(1.025, 1e-15));
  const Hdf5File h(full, Hdf5File::Mode::ReadOnly);
  CHECK(h.stringAttribute("/scale", "state") == "full");
  CHECK_THAT(at(h, "/timeseries/time_s", 0), WithinRel(6.324555320336759, 1e-14));      // 1 s * sqrt(40)
  CHECK_THAT(at(h, "/timeseries/contact_force_N", 0), WithinRel(656000.0, 1e-14));      // 10 N * 40^3 * 1.025
  CHECK_THAT(at(h, "/timeseries/contact_force_N", 1), WithinRel(-262400.0, 1e-14));     // -4 N
  CHECK_THAT(at(h, "/timeseries/contact_torque_Nm", 0), WithinRel(5248000.0, 1e-14));   // 2 N m * 40^4 * 1.025
  CHECK_THAT(at(h, "/timeseries/position_m", 0), WithinRel(228.0, 1e-14));             // 5.7 m * 40
  CHECK_THAT(at(h, "/timeseries/velocity_mps", 0), WithinRel(1.8973665961010275, 1e-14));   // 0.3 m/s * sqrt(40)
  CHECK(at(h, "/timeseries/rpy_rad", 0) == 0.1);                                       // angles keep
  CHECK_THAT(at(h, "/timeseries/angular_velocity_radps", 2), WithinRel(0.031622776601683794, 1e-14));
  CHECK_THAT(at(h, "/counters/kinetic_energy_J", 0), WithinRel(2624000.0, 1e-14));     // 1 J * 40^4 * 1.025
  CHECK(at(h, "/timings/broad_phase_s", 0) == 0.004);                                  // wall clock keeps
  CHECK(h.read<std::int64_t>("/timeseries/step").at(0) == 100);                        // integers keep
  CHECK_THAT(at(h, "/snapshots/000100/thickness_m", 0), WithinRel(1.5, 1e-14));        // 3.75 cm -> 1.5 m
  const auto xy = h.read<double>("/snapshots/000100/vertices_m");
  CHECK_THAT(*std::max_element(xy.begin(), xy.end()), WithinRel(80.0, 1e-14));         // x = 2 m -> 80 m
  CHECK_THAT(h.doubleAttribute("/snapshots/000100", "time_s"), WithinRel(6.324555320336759, 1e-14));
  CHECK_THAT(h.doubleAttribute("/", "time_step_s"), WithinRel(0.06324555320336759, 1e-14));
  CHECK_THAT(h.doubleAttribute("/towing", "speed_mps"), WithinRel(1.8973665961010275, 1e-14));
  CHECK_THAT(h.doubleAttribute("/towing", "distance_m"), WithinRel(320.0, 1e-14));
  CHECK(h.doubleAttribute("/summary", "wall_time_s") == 3.0);
  CHECK(h.doubleAttribute("/scale", "lambda") == 40);
}

TEST_CASE("model -> full -> model gives back every number", "[io][froude]") {
  const std::string dir = tempDir("round_trip");
  const std::string model = modelResult(dir), full = dir + "/full.h5", back = dir + "/back.h5";
  scaleResultFile(model, full, ScaleTarget::Full);
  const ScaleReport rep = scaleResultFile(full, back, ScaleTarget::Model);
  CHECK(rep.datasets_scaled >= 20);
  const Hdf5File a(model, Hdf5File::Mode::ReadOnly), b(back, Hdf5File::Mode::ReadOnly), c(full, Hdf5File::Mode::ReadOnly);
  std::size_t changed_at_full = 0, compared = 0;
  forEachDataset(a, "/", [&](const std::string& p) {
    if (!a.isFloatDataset(p)) return;
    const auto va = a.read<double>(p), vb = b.read<double>(p), vc = c.read<double>(p);
    REQUIRE(va.size() == vb.size());
    for (std::size_t i = 0; i < va.size(); ++i) {
      INFO(p << "[" << i << "]");
      CHECK_THAT(vb[i], WithinRel(va[i], 1e-14) || Catch::Matchers::WithinAbs(va[i], 1e-300));
      changed_at_full += vc[i] != va[i];
      ++compared;
    }
  });
  CHECK(compared > 50);
  CHECK(changed_at_full > 0);
  CHECK(b.stringAttribute("/scale", "state") == "model");
  CHECK_THAT(b.doubleAttribute("/", "time_step_s"), WithinRel(0.01, 1e-14));
}

TEST_CASE("scaling refuses a file already at the target scale and writing over its input", "[io][froude]") {
  const std::string dir = tempDir("refuse");
  const std::string model = modelResult(dir);
  CHECK_THROWS_AS(scaleResultFile(model, dir + "/again.h5", ScaleTarget::Model), InputError);
  CHECK_FALSE(std::filesystem::exists(dir + "/again.h5"));
  CHECK_THROWS_AS(scaleResultFile(model, model, ScaleTarget::Full), InputError);
}
