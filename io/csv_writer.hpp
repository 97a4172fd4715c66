#pragma once
// The per-step CSV of Metrikin Sec. 6.1: one row per time step, fixed-point notation with the requested
// number of digits after the decimal point, all vectors in the world frame. The columns are time, step and
// the components of the selected channel groups (OutputSettings::channels; empty selects all), in the
// order of kCsvColumns. The header names each column with its unit, e.g. "contact_force_x [N]".
#include "kernels/types/step_record.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace icetank {

// One 3-vector of a CSV channel group: its column stem, unit, components and where it lives in StepRecord.
struct CsvVectorColumn {
  const char* group;                    // channel group name of OutputSettings::channels
  const char* stem;                     // column name stem: "<stem>_<component> [<unit>]"
  const char* unit;
  std::array<const char*, 3> components;
  Eigen::Vector3d StepRecord::*member;
};

// The Sec. 6.1 channels. The hull-load group repeats the joint force with the pure joint torque about the
// centre of mass; the joint-load group reports tau_joint + (r_CoM - r_joint) x f_joint (see StepRecord).
inline const std::array<CsvVectorColumn, 14> kCsvColumns = {{
    {"contact_load", "contact_force", "N", {"x", "y", "z"}, &StepRecord::contact_force_N},
    {"contact_load", "contact_torque", "N m", {"x", "y", "z"}, &StepRecord::contact_torque_Nm},
    {"joint_load", "joint_force", "N", {"x", "y", "z"}, &StepRecord::joint_force_N},
    {"joint_load", "joint_torque", "N m", {"x", "y", "z"}, &StepRecord::joint_torque_Nm},
    {"hull_load", "hull_force", "N", {"x", "y", "z"}, &StepRecord::joint_force_N},
    {"hull_load", "hull_torque", "N m", {"x", "y", "z"}, &StepRecord::hull_torque_Nm},
    {"thrust", "thrust_force", "N", {"x", "y", "z"}, &StepRecord::thrust_force_N},
    {"thrust", "thrust_torque", "N m", {"x", "y", "z"}, &StepRecord::thrust_torque_Nm},
    {"mooring", "mooring_force", "N", {"x", "y", "z"}, &StepRecord::mooring_force_N},
    {"pose", "position", "m", {"x", "y", "z"}, &StepRecord::position_m},
    {"pose", "attitude", "rad", {"roll", "pitch", "yaw"}, &StepRecord::rpy_rad},
    {"velocity", "velocity", "m/s", {"x", "y", "z"}, &StepRecord::velocity_mps},
    {"velocity", "angular_velocity", "rad/s", {"x", "y", "z"}, &StepRecord::angular_velocity_radps},
    {"rpy_rates", "attitude_rate", "rad/s", {"roll", "pitch", "yaw"}, &StepRecord::rpy_rates_radps},
}};

// The channel group names, in column order (what OutputSettings::channels may list).
std::vector<std::string> csvChannelGroups();

// Checks a channel selection; throws InputError naming `scenario_file` and the <output><channels> element
// for an unknown group. Returns the selected groups in column order (all when `channels` is empty).
std::vector<std::string> resolveChannelGroups(const std::vector<std::string>& channels,
                                              const std::string& scenario_file = "");

// Writes the CSV file. Opening a path that cannot be written throws InputError.
class CsvWriter {
 public:
  // digits: after the decimal point, 0..17 (17 round-trips a double); channels: groups, empty = all.
  // resume_at_bytes >= 0: continue an existing file (a restarted run) after its first resume_at_bytes
  // bytes, dropping what follows them; the header is then not written again.
  CsvWriter(const std::string& path, int digits, const std::vector<std::string>& channels,
            const std::string& scenario_file = "", std::int64_t resume_at_bytes = -1);
  ~CsvWriter();   // closes
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void writeRow(const StepRecord& r);   // one line: time [s], step, then the selected components
  void flush();                         // to the OS, so a run that dies keeps its rows
  void close();                         // idempotent
  std::int64_t bytesWritten();          // file size after a flush: the restart point of a checkpoint
  const std::vector<std::string>& header() const { return header_; }   // column names with units

 private:
  std::string path_;
  int digits_ = 6;
  std::vector<const CsvVectorColumn*> columns_;
  std::vector<std::string> header_;
  std::FILE* file_ = nullptr;
  std::string line_;   // reused row buffer: no allocation per row after the first
};

}  // namespace icetank
