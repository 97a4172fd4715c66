#pragma once
// The facade the simulation calls to record a run (issue 2 "Output"; layout in docs/output.md):
//   - the per-step CSV of Metrikin Sec. 6.1 (io/csv_writer),
//   - one HDF5 result: extendible, chunked, deflate-compressed time series with `units` attributes,
//     counters and stage timings per step, floe snapshots every N steps, the vessel's static geometry,
//     fracture events, the scenario text and build information as root attributes,
//   - an XDMF file beside it so ParaView opens the snapshots as polygons (io/xdmf_writer).
//
// Crash safety: steps and events are buffered in memory and written, then H5Fflush'ed, every
// kFlushEverySteps steps, every kFlushEveryWallSeconds of wall time and after every snapshot; between those
// points HDF5 is not touched, so a run that dies (exception, Ctrl-C, NaN diagnostic, kill) leaves a file that
// opens and holds every flushed step, and a reader may open the file while it is written (docs/output.md).
// close() is idempotent and called from the destructor.
//
// Restart (docs/output.md "Checkpoints"): saveState records how far the files are written; the resuming
// constructor opens them again, drops whatever a killed run wrote after that point and appends from it, so
// the continued files hold every step exactly once.
#include "io/csv_writer.hpp"
#include "io/hdf5_file.hpp"
#include "kernels/types/scenario.hpp"
#include "kernels/types/step_record.hpp"
#include "kernels/state_stream.hpp"
#include "kernels/world/world.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace icetank {

// One floe field snapshot as stored under /snapshots/NNNNNN (flat arrays, world frame, n floes).
struct FloeSnapshot {
  double time_s = 0;
  std::int64_t step = 0;
  std::vector<std::uint64_t> id, parent_id;      // n each (parent kNoParent for original floes)
  std::vector<std::int32_t> generation;          // n
  std::vector<double> position_m;                // 3n, centre of mass
  std::vector<double> orientation;               // 4n, body -> world quaternion (x, y, z, w)
  std::vector<double> velocity_mps;              // 3n
  std::vector<double> angular_velocity_radps;    // 3n
  std::vector<double> thickness_m;               // n
  std::vector<double> speed_mps;                 // n, |velocity| (a cell field for ParaView)
  std::vector<double> vertices_m;                // 2V, top-view outlines in world xy, CCW, floe after floe
  std::vector<std::uint64_t> vertex_offset{0};   // n+1 into vertices_m (in vertices, not doubles)
  bool has_vessel = false;
  Eigen::Vector3d vessel_position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond vessel_orientation = Eigen::Quaterniond::Identity();   // body -> world
  Eigen::Vector3d vessel_velocity_mps = Eigen::Vector3d::Zero();
  std::vector<double> level_ice_vertices_m;      // 2L, level ice sheet outlines, world xy
  std::vector<std::uint64_t> level_ice_offset{0};   // sheets+1 into level_ice_vertices_m

  std::size_t size() const { return id.size(); }   // floes
};

// Copies the floe field of `world` into a snapshot (outlines transformed to world xy in parallel).
FloeSnapshot captureSnapshot(const World& world);

// The vessel's static geometry in its body frame, stored once under /vessel so a viewer can draw it.
struct VesselGeometry {
  bool present = false;
  std::string name;
  std::vector<double> piece_vertices_m;               // 3V, collision pieces' vertices
  std::vector<std::uint64_t> piece_vertex_offset{0};  // pieces+1 into piece_vertices_m (vertices)
  std::vector<std::uint32_t> face_vertices;           // vertex loops, indices local to their piece
  std::vector<std::uint64_t> face_offset{0};          // faces+1 into face_vertices
  std::vector<std::uint64_t> piece_face_offset{0};    // pieces+1 into the faces
  std::vector<double> footprint_m;                    // 2K, per piece: CCW convex hull of its xy projection
  std::vector<std::uint64_t> footprint_offset{0};     // pieces+1 into footprint_m (vertices)
  std::vector<double> fluid_vertices_m;               // 3M, fluid mesh
  std::vector<std::uint32_t> fluid_triangles;         // 3T
};

// Builds the static vessel geometry of `world` (empty when it has no vessel).
VesselGeometry captureVesselGeometry(const World& world);

// What the run ends with, for /summary.
struct RunSummary {
  std::string status = "completed";    // or "aborted: <reason>"
  std::int64_t steps = 0;
  double simulated_time_s = 0;
  double wall_time_s = 0;
  std::int64_t final_floes = 0;
  std::int64_t total_fractures = 0;
  // Error control of the contact solver (docs/solver.md): steps that hit the iteration cap.
  std::int64_t solver_capped_steps = 0;
  double solver_reference_speed_mps = 0;
  double solver_tolerance = 0;
  double solver_hull_tolerance = 0;   // 0: the hull-load criterion was off
  std::int64_t solver_max_iterations = 0;
};

class XdmfWriter;

class ResultWriter {
 public:
  static constexpr int kFlushEverySteps = 256;   // K: steps between flushes of the time series
  static constexpr double kFlushEveryWallSeconds = 2.0;   // and at least this often: a kill loses at most ~2 s

  // Creates out_dir, the CSV (unless OutputSettings::csv_file is empty) and the HDF5 result (unless
  // hdf5_file is empty) with the root attributes; `threads` is recorded as the run's thread count.
  ResultWriter(const Scenario& scenario, const std::string& out_dir, int threads);
  // Continues the files of a run in out_dir from the position `resume` holds (written by saveState).
  // Throws InputError naming the file when they are missing or shorter than the checkpoint says.
  ResultWriter(const Scenario& scenario, const std::string& out_dir, int threads, StateReader& resume);
  ~ResultWriter();   // close(), never throws
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;

  void writeStep(const StepRecord& record);               // one CSV row, one buffered HDF5 row
  bool snapshotDue(std::int64_t step) const;              // step % snapshot_interval_steps == 0
  void writeSnapshot(const World& world);                 // /snapshots/NNNNNN, then flush
  void writeSnapshot(const FloeSnapshot& snapshot);
  void writeVesselGeometry(const VesselGeometry& geometry);   // /vessel, once (the first snapshot does it)
  void writeFractureEvents(const std::vector<FractureEvent>& events);   // buffered, appended at flush
  // The vessel's contacts of `step`, written into that step's snapshot (…/vessel_contacts) when it is taken.
  void setVesselContacts(std::int64_t step, VesselContactRecord contacts);
  // With <output><vessel_contacts_every_step>: the contacts of the step whose row writeStep writes next,
  // buffered and appended to /vessel_contacts with the time series (contact rows offset[r]..offset[r+1] belong
  // to time-series row r).
  bool vesselContactsEveryStep() const { return h5_ && scenario_.output.vessel_contacts_every_step; }
  void addStepVesselContacts(std::int64_t step, const VesselContactRecord& contacts);
  void writeSummary(const RunSummary& summary);           // /summary attributes, then flush
  void flush();                                           // buffered rows to HDF5, H5Fflush, CSV fflush
  void close();                                           // flush, final XDMF, close files; idempotent
  void saveState(StateWriter& out);                       // flush, then the position of every file

  std::string csvPath() const { return csv_path_; }      // "" when there is no CSV
  std::string hdf5Path() const { return hdf5_path_; }    // "" when there is no HDF5
  std::string xdmfPath() const { return xdmf_path_; }
  std::int64_t stepsWritten() const { return steps_written_; }

 private:
  void openFiles(const std::string& out_dir, std::int64_t csv_resume_bytes);
  void writeRootAttributes(int threads);
  void createTimeSeries();
  void truncateTo(StateReader& resume);
  void writeRigAndScale();
  void writeTankGeometry();
  void appendPending();
  void appendStepContacts();

  Scenario scenario_;   // copy: the output settings and the source path outlive the caller's object
  std::string csv_path_, hdf5_path_, xdmf_path_;
  std::unique_ptr<CsvWriter> csv_;
  std::unique_ptr<Hdf5File> h5_;
  std::unique_ptr<XdmfWriter> xdmf_;
  std::vector<StepRecord> pending_steps_;
  std::vector<FractureEvent> pending_events_;
  std::uint64_t event_children_total_ = 0;
  std::uint64_t events_written_ = 0;
  std::int64_t steps_written_ = 0;
  std::chrono::steady_clock::time_point last_flush_ = std::chrono::steady_clock::now();
  bool vessel_written_ = false;
  bool resuming_ = false;   // the files exist and are continued
  std::vector<double> vessel_fluid_body_m_;   // the fluid mesh in the body frame, moved to each snapshot's pose
  std::uint64_t vessel_fluid_triangles_ = 0;
  VesselContactRecord pending_contacts_;
  std::int64_t pending_contacts_step_ = -1;
  // Every-step vessel contacts: buffered like the steps; totals as written (or buffered) so far.
  VesselContactRecord pending_step_contacts_;
  std::vector<std::int64_t> pending_step_contact_offsets_;   // one per buffered step: the running total after it
  std::vector<std::int64_t> pending_step_contact_steps_;     // one per buffered contact: its step
  std::uint64_t step_contacts_total_ = 0;     // contacts handed over, written or buffered
  std::uint64_t step_contacts_written_ = 0;   // contact rows in the file
  bool closed_ = false;
};

}  // namespace icetank
