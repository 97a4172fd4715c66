#pragma once
// Plain types (kernels/types: no third-party headers beyond Eigen; every stage may include them, none includes
// io/). The scenario: everything an XML input file says (Metrikin Sec. 3.1, three sections: simulation, scene,
// output). Every value carries its unit in its name; docs/scenario.md documents each XML element with unit,
// default and range, and io/scenario_reader.cpp rejects what is wrong with the element path.
#include "kernels/world/world.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace icetank {

// ---- <simulation> ----
// The most steps one run may take, from <steps>, <duration_s>/<time_step_s> or `run --steps`. A step costs at
// least microseconds, so 10^9 steps are days of wall time, far beyond any tank test; and the simulated time,
// a sum of 10^9 time steps in double precision, stays accurate to about 1e-7 of itself (docs/scenario.md).
inline constexpr std::int64_t kMaxSteps = 1'000'000'000;
// The most worker threads (<threads>, `--threads`).
inline constexpr int kMaxThreads = 4096;

struct SimulationSettings {
  int threads = 0;                  // 0: all hardware threads (the command line overrides)
  double time_step_s = 0.01;
  std::int64_t steps = 1000;        // or duration_s / time_step_s when <duration_s> is given
  // Contact solver (docs/solver.md). Error control: iterate until the estimated impulse error relative to the
  // step's largest impulse is below solver_tolerance; at most solver_max_iterations.
  // solver_tolerance = 0 runs exactly solver_max_iterations (the paper's fixed count, <solver_iterations>).
  // pgs: graph-coloured projected Gauss-Seidel; apgd: accelerated projected gradient descent; nncg: PGS with
  // the nonsmooth nonlinear conjugate gradient step (docs/solver.md).
  enum class Solver { Pgs, Apgd, Nncg } solver = Solver::Pgs;
  double solver_tolerance = 3e-3;   // dimensionless: estimated impulse error / largest impulse of the step
  // And, when > 0, estimated error of the hull's summed impulse / that sum (docs/solver.md "Frozen states":
  // the field criterion alone left the mean hull load of default and level_icebreaker 4-7 % per halving).
  double solver_hull_tolerance = 0.0125;
  int solver_max_iterations = 2000;
  double solver_reference_speed_mps = 0;   // 0: derived from the scene (referenceSpeed, scenarios/); residual scale
  int split_impulse_iterations = 10;       // fixed: position correction produces no load
  std::uint64_t seed = 1;           // seeds every random draw of the run (gamma of crushing, N_wedges, ...)
  enum class Friction { Isotropic, Pyramid } friction = Friction::Isotropic;
  enum class VesselConstraints { Sequential, MassSplitting } vessel_constraints = VesselConstraints::Sequential;
  double split_impulse_beta0 = 0.8; // beta_0 of the split-impulse position correction (Sec. 5.6)
  // Broad phase (collision/broad_phase.hpp, docs/collision.md): grid cell edge = largest small-floe extent /
  // broad_phase_cells_per_extent; a floe wider than broad_phase_big_floe_factor x the mean extent is queried,
  // not inserted; the cell table is dense when compact unless `sorted` is asked for. The pairs, and so the
  // results, do not depend on them: only the time of the stage does (perf/RESULTS.md).
  int broad_phase_cells_per_extent = 2;
  double broad_phase_big_floe_factor = 4.0;
  enum class CellTable { Auto, Sorted } broad_phase_cell_table = CellTable::Auto;
  // Growth of the floes' broad-phase boxes, a fraction of their mean AABB extent: a floe is re-queried only
  // once it may have moved that far (collision/broad_phase.hpp). The pairs it adds have no contact, so the
  // results do not depend on it.
  double broad_phase_margin_per_extent = 0.002;
};

// ---- <scene><vessel> ----
struct VesselSpec {
  bool present = false;
  std::string fluid_mesh_path;       // OBJ, closed; resolved relative to the scenario file
  std::string collision_mesh_path;   // OBJ, one convex piece per object/group
  std::string builtin_hull;          // instead of files: "box", "ship", "wigley", "cylinder", "cone" (scenarios/)
  std::vector<std::pair<std::string, double>> builtin_parameters;   // e.g. length_m, beam_m, draft_m
  double scale = 1.0;                // lambda, applied to both meshes
  double mass_kg = 0;                // 0: displacement at the initial draft (rho_w * submerged volume)
  std::optional<Eigen::Vector3d> center_of_gravity_m;   // mesh frame; default: volume centroid
  std::optional<Eigen::Matrix3d> inertia_kgm2;          // about the CoG in the mesh frame; default from mesh
  Eigen::Vector3d initial_position_m = Eigen::Vector3d::Zero();   // of the CoG, world frame
  Eigen::Vector3d initial_rpy_rad = Eigen::Vector3d::Zero();      // Cardan angles roll, pitch, yaw
  Eigen::Vector3d initial_velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_angular_velocity_radps = Eigen::Vector3d::Zero();
};

// ---- <scene><tank> ----
struct TankSpec {
  double length_m = 100, width_m = 20, depth_m = 5;   // region [0, L] x [-W/2, W/2]; walls outside it
  bool walls = true;
};

// A per-floe quantity drawn from a distribution (the paper's floes are all alike; Sec. 7).
struct Distribution {
  enum class Kind { Constant, Normal, LogNormal, Uniform } kind = Kind::Constant;
  double value = 0;               // constant value, or mean (normal), or median (lognormal)
  double spread = 0;              // standard deviation (normal), sigma of ln (lognormal), half width (uniform)
  double min = -1e300, max = 1e300;   // bounds (the draw is clamped)
};

// ---- <scene><ice> ----
// Area over which sigma_c acts in the crushing limit (docs/crushing.md): the hull surface in contact with the
// ice, right for sloping and vertical faces, or the paper's A_polygon / max(0.05, n_z N) (Metrikin 2014,
// Sec. 5.2.2), whose 0.05 cut-off leaves vertical walls about 20 N d / h times too strong (d: penetration).
enum class CrushingAreaModel { Contact, Paper };

struct IceProperties {
  double density_kgpm3 = 900;
  Distribution thickness_m{Distribution::Kind::Constant, 1.0};
  Distribution flexural_strength_Pa{Distribution::Kind::Constant, 5e5};
  Distribution compressive_strength_Pa{Distribution::Kind::Constant, 2e6};
  double youngs_modulus_Pa = 5e9;
  double poisson_ratio = 0.3;
  bool breakable = true;            // fracture on/off
  double breakable_length_ratio = 20;   // L_breakable: a floe is breakable when area > L * h^2 (Sec. 5.2)
  double split_length_factor = 2.0;     // S_k of the splitting criterion (Sec. 5.5.2)
  double narrowness_ratio = 5.0;        // R_size of the splitting test (Alg. 9)
  double geometric_scale = 1.0;         // scales the flake area (2e-4 m^2) and cleaning edge (5 mm) thresholds
  CrushingAreaModel crushing_area_model = CrushingAreaModel::Contact;   // sigma_c acts on this area
};

// ---- <scene><fluid> ----
struct FluidProperties {
  double density_kgpm3 = 1025;
  double form_drag_coefficient = 0.85;
  double skin_drag_coefficient = 5e-4;
  double angular_drag_coefficient = 0.1;
  AngularDragModel angular_drag_model = AngularDragModel::Viscous;
  Eigen::Vector3d current_mps = Eigen::Vector3d::Zero();
  double current_turn_rate_radps = 0;     // curvilinear drift: the current direction turns at this rate
  Eigen::Vector3d ice_initial_velocity_mps = Eigen::Vector3d::Zero();
};

// ---- <scene><ice_field> ----
struct IceFieldSpec {
  enum class Kind { None, Level, Random, Grid, SizeDistributed, Dense, File } kind = Kind::None;
  // Region of the field (world frame, inside the tank).
  double x_min_m = 0, x_max_m = 50, y_min_m = -10, y_max_m = 10;
  double concentration = 0.7;      // target, 0..1
  std::uint64_t seed = 1;
  // Paper algorithm parameters (Sec. 4.3.2), with the paper's names.
  enum class Shape { Rectangular, Polygonal } shape = Shape::Polygonal;
  double d_min_m = 0.1, d_max_m = 0.5;   // floe size bounds
  int n_size = 3;
  double d_lim = 3;                // largest side ratio
  int n_ver = 8;
  double t_m = 0.1;                // vertex spacing of the Fig. 13 construction
  int n_fails = 1024;
  double j_pos = 0.1, j_rot = 0.2;
  int n_expand = 7;
  int n_trials = 64;
  double margin_b_m = 1.0;         // safety margin thickness b
  // Grid field
  double grid_jitter = 0.1;        // fraction of the cell size
  // Size-distributed and dense fields
  enum class SizeLaw { PowerLaw, LogNormal } size_law = SizeLaw::PowerLaw;
  double size_exponent = 2.0;      // power-law exponent of the floe size pdf
  double size_median_m = 1.0, size_sigma = 0.5;   // lognormal
  // Level ice
  double level_thickness_slope = 0;    // relative change of thickness per metre along x
  // File field
  std::string floe_file_path;
};

// ---- <scene><simulation_type> ----
struct TowingSpec {
  double speed_mps = 0;            // carriage speed along +x
  double distance_m = 1e300;       // the carriage comes to rest after this distance
  double stop_time_s = 2.0;        // braking time from speed_mps to rest (0: in one step); issue 17
  // Towed distance [m] at which braking starts so that the carriage rests at distance_m: the braking covers
  // v^2 / (2 a) = v T / 2 at the constant deceleration a = v / T (not below 0; distance_m when T = 0).
  double brakingStart_m() const {
    const double d = distance_m - 0.5 * speed_mps * stop_time_s;
    return d > 0 ? d : 0.0;
  }
  std::optional<double> joint_height_m;   // default: initial CoG height
  double carriage_height_m = 2;    // for visualisation only
};
struct DpSpec {
  Eigen::Vector3d setpoint{0, 0, 0};     // x [m], y [m], heading [rad]
  Eigen::Vector3d kp{0, 0, 0}, ki{0, 0, 0}, kd{0, 0, 0};   // per DOF (surge/sway in N/m, yaw in N m/rad)
  Eigen::Vector3d max_thrust{1e300, 1e300, 1e300};         // surge [N], sway [N], yaw [N m]
  double reference_filter_period_s = 10;  // second-order reference model natural period
};
struct MooringLine {
  Eigen::Vector3d anchor_m = Eigen::Vector3d::Zero();      // world
  Eigen::Vector3d fairlead_body_m = Eigen::Vector3d::Zero();   // vessel body frame (mesh frame before CoG shift)
  double stiffness_Npm = 0;
  double pretension_N = 0;
  enum class Model { LinearSpring, Catenary } model = Model::LinearSpring;
  double weight_per_length_Npm = 0;    // catenary: submerged weight per metre
  double length_m = 0;                 // catenary: unstretched length
};
struct SimulationType {
  enum class Kind { FreeRunning, Towing, Dp, Moored, Fixed } kind = Kind::FreeRunning;
  Eigen::Vector3d thrust_force_N = Eigen::Vector3d::Zero();    // vessel frame (free running)
  Eigen::Vector3d thrust_torque_Nm = Eigen::Vector3d::Zero();
  TowingSpec towing;
  DpSpec dp;
  std::vector<MooringLine> mooring;
};

// ---- <scene><full_scale> ---- Froude scaling of the results (issue 17; `icetank scale`, docs/output.md).
struct FullScaleSpec {
  std::optional<double> lambda;          // geometric scale full / model (40 for 1:40); default 1 / vessel scale
  double water_density_kgpm3 = 1025;     // sea water at full scale (the model's is <fluid><density_kgpm3>)
};

struct SceneSettings {
  VesselSpec vessel;
  TankSpec tank;
  Eigen::Vector3d gravity_mps2{0, 0, -9.81};
  IceProperties ice;
  FluidProperties fluid;
  ContactProperties contact[3];     // ice-ice, ice-structure, ice-boundary
  IceFieldSpec ice_field;
  SimulationType type;
  FullScaleSpec full_scale;
};

// The Froude scale lambda of a scene: <full_scale><lambda>, else the inverse of the vessel's mesh scale (a hull
// given at full scale and scaled down by <vessel><scale> 0.025 is a 1:40 model), else 1.
inline double froudeLambda(const SceneSettings& s) {
  if (s.full_scale.lambda) return *s.full_scale.lambda;
  return s.vessel.present && s.vessel.scale > 0 ? 1.0 / s.vessel.scale : 1.0;
}

// ---- <output> ----
struct OutputSettings {
  std::string directory = "icetank-out";
  std::string csv_file = "timeseries.csv";     // empty: no CSV
  std::string hdf5_file = "result.h5";         // empty: no HDF5
  int digits = 6;                              // after the decimal point, CSV
  std::vector<std::string> channels;           // empty: all (contact_load, joint_load, hull_load, thrust, pose, velocity, rpy_rates)
  int snapshot_interval_steps = 10;            // floe snapshots every N steps; 0: none
  int console_interval_steps = 0;              // 0: about every 1 % of the run
  // The vessel's contacts of every step under /vessel_contacts (docs/output.md), not only with the snapshots:
  // for contact-level load studies (pressure distributions, contact statistics). Off by default: a dense run
  // writes hundreds of contacts per step.
  bool vessel_contacts_every_step = false;
  // Checkpoints (docs/output.md "Checkpoints"): written into the output folder every interval of wall time
  // and/or simulated time, and when the run is stopped by SIGINT/SIGTERM. Empty file name: none at all.
  std::string checkpoint_file = "checkpoint.ckpt";
  double checkpoint_interval_wall_s = 1800;    // 0: not by wall time
  double checkpoint_interval_sim_s = 0;        // 0: not by simulated time
};

struct Scenario {
  std::string source_path;     // file it came from ("" for built-in scenes)
  std::string source_text;     // XML text, stored in the HDF5 result
  SimulationSettings simulation;
  SceneSettings scene;
  OutputSettings output;
};

}  // namespace icetank
