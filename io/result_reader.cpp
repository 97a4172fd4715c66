// Reading a result file back (see result_reader.hpp).
#include "io/result_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace icetank {

ResultReader::ResultReader(const std::string& path) : file_(path, Hdf5File::Mode::ReadOnly) {
  if (!file_.exists("/snapshots")) return;
  for (const std::string& name : file_.listGroup("/snapshots")) {
    const std::string g = "/snapshots/" + name;
    SnapshotInfo s;
    s.group = g;
    s.step = file_.intAttribute(g, "step");
    s.time_s = file_.doubleAttribute(g, "time_s");
    s.floes = file_.intAttribute(g, "floes");
    snapshots_.push_back(s);
  }
  std::sort(snapshots_.begin(), snapshots_.end(),
            [](const SnapshotInfo& a, const SnapshotInfo& b) { return a.step < b.step; });
}

std::string ResultReader::attribute(const std::string& name) const { return file_.stringAttribute("/", name); }
double ResultReader::numberAttribute(const std::string& name) const { return file_.doubleAttribute("/", name); }

Series ResultReader::series(const std::string& dataset_path) const {
  Series s;
  std::vector<std::uint64_t> shape;
  s.values = file_.read<double>(dataset_path, &shape);   // HDF5 converts int64 counters to double
  s.rows = shape.empty() ? 1 : shape[0];
  s.cols = shape.size() > 1 ? shape[1] : 1;
  if (file_.hasAttribute(dataset_path, "units")) s.units = file_.stringAttribute(dataset_path, "units");
  return s;
}

std::vector<std::string> ResultReader::seriesNames(const std::string& group) const {
  return file_.exists(group) ? file_.listGroup(group) : std::vector<std::string>{};
}

std::uint64_t ResultReader::steps() const {
  const auto s = file_.shape("/timeseries/time_s");
  return s.empty() ? 0 : s[0];
}

std::size_t ResultReader::nearestSnapshot(double time_s) const {
  if (snapshots_.empty()) throw std::runtime_error("result file '" + path() + "' holds no snapshots");
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < snapshots_.size(); ++i) {
    const double d = std::abs(snapshots_[i].time_s - time_s);
    if (d < best_d) {   // strict: ties go to the earlier snapshot
      best_d = d;
      best = i;
    }
  }
  return best;
}

FloeSnapshot ResultReader::readSnapshot(std::size_t index) const {
  const SnapshotInfo& info = snapshots_.at(index);
  const std::string& g = info.group;
  FloeSnapshot s;
  s.time_s = info.time_s;
  s.step = info.step;
  s.id = file_.read<std::uint64_t>(g + "/id");
  s.parent_id = file_.read<std::uint64_t>(g + "/parent_id");
  s.generation = file_.read<std::int32_t>(g + "/generation");
  s.position_m = file_.read<double>(g + "/position_m");
  s.orientation = file_.read<double>(g + "/orientation");
  s.velocity_mps = file_.read<double>(g + "/velocity_mps");
  s.angular_velocity_radps = file_.read<double>(g + "/angular_velocity_radps");
  s.thickness_m = file_.read<double>(g + "/thickness_m");
  s.speed_mps = file_.read<double>(g + "/speed_mps");
  s.vertices_m = file_.read<double>(g + "/vertices_m");
  s.vertex_offset = file_.read<std::uint64_t>(g + "/vertex_offset");
  if (file_.exists(g + "/vessel_position_m")) {
    const auto p = file_.read<double>(g + "/vessel_position_m");
    const auto q = file_.read<double>(g + "/vessel_orientation");
    const auto v = file_.read<double>(g + "/vessel_velocity_mps");
    s.has_vessel = true;
    s.vessel_position_m = {p[0], p[1], p[2]};
    s.vessel_orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);   // stored x, y, z, w
    s.vessel_velocity_mps = {v[0], v[1], v[2]};
  }
  if (file_.exists(g + "/level_ice_offset")) {
    s.level_ice_vertices_m = file_.read<double>(g + "/level_ice_vertices_m");
    s.level_ice_offset = file_.read<std::uint64_t>(g + "/level_ice_offset");
  }
  return s;
}

VesselGeometry ResultReader::vesselGeometry() const {
  VesselGeometry v;
  if (!file_.exists("/vessel")) return v;
  v.present = true;
  v.name = file_.stringAttribute("/vessel", "name");
  v.piece_vertices_m = file_.read<double>("/vessel/piece_vertices_m");
  v.piece_vertex_offset = file_.read<std::uint64_t>("/vessel/piece_vertex_offset");
  v.face_vertices = file_.read<std::uint32_t>("/vessel/face_vertices");
  v.face_offset = file_.read<std::uint64_t>("/vessel/face_offset");
  v.piece_face_offset = file_.read<std::uint64_t>("/vessel/piece_face_offset");
  v.footprint_m = file_.read<double>("/vessel/footprint_m");
  v.footprint_offset = file_.read<std::uint64_t>("/vessel/footprint_offset");
  v.fluid_vertices_m = file_.read<double>("/vessel/fluid_vertices_m");
  v.fluid_triangles = file_.read<std::uint32_t>("/vessel/fluid_triangles");
  return v;
}

TankInfo ResultReader::tank() const {
  TankInfo t;
  if (!file_.exists("/tank")) return t;
  t.length_m = file_.doubleAttribute("/tank", "length_m");
  t.width_m = file_.doubleAttribute("/tank", "width_m");
  t.depth_m = file_.doubleAttribute("/tank", "depth_m");
  t.walls = file_.intAttribute("/tank", "walls") != 0;
  return t;
}

std::vector<StoredFractureEvent> ResultReader::fractureEvents() const {
  std::vector<StoredFractureEvent> out;
  const std::string g = "/events/fracture";
  if (!file_.exists(g + "/time_s")) return out;
  const auto t = file_.read<double>(g + "/time_s");
  const auto parent = file_.read<std::int64_t>(g + "/parent_id");
  const auto level = file_.read<std::int64_t>(g + "/level_ice");
  const auto mode = file_.read<std::int64_t>(g + "/mode");
  const auto load = file_.read<double>(g + "/load_N");
  const auto children = file_.read<std::int64_t>(g + "/children_ids");
  const auto offset = file_.read<std::int64_t>(g + "/children_offset");
  if (offset.size() != t.size() + 1)
    throw Hdf5Error(path(), g + "/children_offset", "expected one more row than /events/fracture/time_s");
  for (std::size_t e = 0; e < t.size(); ++e) {
    StoredFractureEvent ev;
    ev.time_s = t[e];
    ev.parent_id = parent[e];
    ev.level_ice = level[e];
    ev.mode = mode[e];
    ev.load_N = load[e];
    ev.children_ids.assign(children.begin() + offset[e], children.begin() + offset[e + 1]);
    out.push_back(std::move(ev));
  }
  return out;
}

}  // namespace icetank
