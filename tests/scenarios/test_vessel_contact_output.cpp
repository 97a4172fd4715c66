// Per-contact output of the vessel at each snapshot (scenarios/step/vessel_contact_output.hpp; issue 17, item 2).
// Oracle: the contacts add up to the step's contact_force_N and contact_torque_Nm (the same impulses summed
// by another path, the solver's vesselContactLoad); normals are unit, frictions orthogonal to them; every floe
// id names a floe of the snapshot or one that broke in that very step.
#include <catch2/catch.hpp>

#include "io/hdf5_file.hpp"
#include "scenarios/scene/builtin.hpp"
#include "scenarios/step/simulation.hpp"

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>

using namespace icetank;

TEST_CASE("the vessel's contacts at a snapshot add up to the step's contact load", "[scenarios][output]") {
  const auto dir = std::filesystem::temp_directory_path() / ("icetank_test_contacts_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  Scenario sc = loadScenario("default");   // the bow reaches the ice at t = 2 s
  sc.output.snapshot_interval_steps = 125;
  SimulationOptions o;
  o.output_directory = dir.string();
  o.steps = 375;
  {
    Simulation sim(sc, o);
    sim.run();
  }
  const Hdf5File h((dir / "result.h5").string(), Hdf5File::Mode::ReadOnly);
  CHECK_FALSE(h.exists("/snapshots/000000/vessel_contacts"));   // no step has run at the initial snapshot
  const auto force = h.read<double>("/timeseries/contact_force_N");
  const auto torque = h.read<double>("/timeseries/contact_torque_Nm");
  const auto com = h.read<double>("/timeseries/position_m");
  std::size_t contacts_seen = 0;
  for (const std::int64_t step : {125, 250, 375}) {
    char g[64];
    std::snprintf(g, sizeof g, "/snapshots/%06lld/vessel_contacts", static_cast<long long>(step));
    INFO(g);
    REQUIRE(h.exists(g));
    const std::string c = g;
    const auto p = h.read<double>(c + "/point_m"), n = h.read<double>(c + "/normal");
    const auto fn = h.read<double>(c + "/normal_force_N"), ft = h.read<double>(c + "/friction_force_N");
    const auto partner = h.read<std::uint8_t>(c + "/partner");
    const auto ids = h.read<std::uint64_t>(c + "/floe_id");
    const std::size_t m = fn.size();
    // Ids that may be touched: the snapshot's floes, and floes that broke in that step (gone from it).
    auto known = h.read<std::uint64_t>(std::string(g).substr(0, c.rfind('/')) + "/id");
    for (const std::int64_t parent : h.read<std::int64_t>("/events/fracture/parent_id")) known.push_back(static_cast<std::uint64_t>(parent));
    CHECK(h.intAttribute(c, "contacts") == static_cast<std::int64_t>(m));
    REQUIRE(p.size() == 3 * m);
    const std::size_t row = static_cast<std::size_t>(step - 1);   // time series row of this step
    const Eigen::Vector3d r_com(com[3 * row], com[3 * row + 1], com[3 * row + 2]);
    Eigen::Vector3d f_sum = Eigen::Vector3d::Zero(), t_sum = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < m; ++k) {
      const Eigen::Vector3d nk(n[3 * k], n[3 * k + 1], n[3 * k + 2]), tk(ft[3 * k], ft[3 * k + 1], ft[3 * k + 2]);
      CHECK(nk.norm() == Approx(1).epsilon(1e-12));
      CHECK(std::abs(nk.dot(tk)) <= 1e-9 * (1 + tk.norm()));
      CHECK(fn[k] >= 0);
      const Eigen::Vector3d f = fn[k] * nk + tk;
      f_sum += f;
      t_sum += (Eigen::Vector3d(p[3 * k], p[3 * k + 1], p[3 * k + 2]) - r_com).cross(f);
      CHECK((partner[k] == 0) == (ids[k] != ~std::uint64_t{0}));
      if (partner[k] == 0) CHECK(std::find(known.begin(), known.end(), ids[k]) != known.end());
    }
    const Eigen::Vector3d f_ts(force[3 * row], force[3 * row + 1], force[3 * row + 2]);
    const Eigen::Vector3d t_ts(torque[3 * row], torque[3 * row + 1], torque[3 * row + 2]);
    CHECK((f_sum - f_ts).norm() <= 1e-9 * (1 + f_ts.norm()));
    CHECK((t_sum - t_ts).norm() <= 1e-9 * (1 + t_ts.norm()));
    contacts_seen += m;
  }
  CHECK(contacts_seen > 0);   // the last two snapshots are in the ice
  std::filesystem::remove_all(dir);
}

TEST_CASE("the vessel's contacts of every step add up to each step's contact load", "[scenarios][output]") {
  // <output><vessel_contacts_every_step>: one flat row per contact, offsets per time-series row. Oracles: the
  // rows of each step sum to that step's contact_force_N (another summation path), their count is the
  // step's vessel_contacts counter, and a snapshot step's rows are its snapshot's contacts, bit for bit.
  const auto dir = std::filesystem::temp_directory_path() / ("icetank_test_step_contacts_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  Scenario sc = loadScenario("default");
  sc.output.snapshot_interval_steps = 125;
  sc.output.vessel_contacts_every_step = true;
  SimulationOptions o;
  o.output_directory = dir.string();
  o.steps = 300;   // the bow is in the ice from step 200: a hundred steps with contacts
  {
    Simulation sim(sc, o);
    sim.run();
  }
  const Hdf5File h((dir / "result.h5").string(), Hdf5File::Mode::ReadOnly);
  const auto offset = h.read<std::int64_t>("/vessel_contacts/offset");
  const auto step_of = h.read<std::int64_t>("/vessel_contacts/step");
  const auto steps = h.read<std::int64_t>("/timeseries/step");
  const auto counted = h.read<std::int64_t>("/counters/vessel_contacts");
  const auto force = h.read<double>("/timeseries/contact_force_N");
  const auto n = h.read<double>("/vessel_contacts/normal");
  const auto fn = h.read<double>("/vessel_contacts/normal_force_N");
  const auto ft = h.read<double>("/vessel_contacts/friction_force_N");
  REQUIRE(steps.size() == 300);
  REQUIRE(offset.size() == steps.size() + 1);
  CHECK(offset.front() == 0);
  REQUIRE(static_cast<std::size_t>(offset.back()) == fn.size());
  REQUIRE(step_of.size() == fn.size());
  CHECK(h.read<double>("/vessel_contacts/point_m").size() == 3 * fn.size());
  CHECK(h.stringAttribute("/vessel_contacts/normal_force_N", "units") == "N");
  std::size_t rows_with_contacts = 0;
  for (std::size_t r = 0; r < steps.size(); ++r) {
    INFO("row " << r);
    REQUIRE(offset[r + 1] >= offset[r]);
    const auto first = static_cast<std::size_t>(offset[r]), last = static_cast<std::size_t>(offset[r + 1]);
    CHECK(static_cast<std::int64_t>(last - first) == counted[r]);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t k = first; k < last; ++k) {
      CHECK(step_of[k] == steps[r]);
      sum += fn[k] * Eigen::Vector3d(n[3 * k], n[3 * k + 1], n[3 * k + 2]) +
             Eigen::Vector3d(ft[3 * k], ft[3 * k + 1], ft[3 * k + 2]);
    }
    const Eigen::Vector3d f_ts(force[3 * r], force[3 * r + 1], force[3 * r + 2]);
    CHECK((sum - f_ts).norm() <= 1e-9 * (1 + f_ts.norm()));
    rows_with_contacts += last > first ? 1 : 0;
  }
  CHECK(rows_with_contacts >= 50);
  // The hull's residual is the field's maximum over a subset of its rows: never above it, 0 without contacts.
  const auto residual = h.read<double>("/counters/solver_residual_mps");
  const auto hull_residual = h.read<double>("/counters/solver_vessel_residual_mps");
  REQUIRE(hull_residual.size() == steps.size());
  for (std::size_t r = 0; r < steps.size(); ++r) {
    CHECK(hull_residual[r] <= residual[r]);
    if (counted[r] == 0) CHECK(hull_residual[r] == 0);
  }
  // The snapshot at step 250 holds the same contacts as row 249 of the every-step record.
  const std::size_t first = static_cast<std::size_t>(offset[249]), last = static_cast<std::size_t>(offset[250]);
  const auto snap = h.read<double>("/snapshots/000250/vessel_contacts/normal_force_N");
  REQUIRE(snap.size() == last - first);
  CHECK(std::equal(snap.begin(), snap.end(), fn.begin() + static_cast<std::ptrdiff_t>(first)));
  std::filesystem::remove_all(dir);
}
