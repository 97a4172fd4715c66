#pragma once
// The sweep summary (docs/sweep.md): OUT/summary.h5 (through io/hdf5_file) and OUT/summary.csv, one row per
// run in index order, computed only from the run folders (markers and result.h5 read with ResultReader), so
// it is the same bit for bit, wall times aside, however the runs were executed (serially, J at a time, across
// MPI ranks, as Slurm array tasks). Statistics are over every written time step: mean and standard deviation
// (population, 1/n) of the signed value, maximum and percentile of |value| (linear interpolation between
// order statistics), per component x, y, z and for the magnitude of the vector.
#include "scenarios/sweep/sweep_plan.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace icetank {

struct SweepComponentStats {
  double mean = 0, std_dev = 0;   // of the signed values
  double max_abs = 0;             // max |value|
  double percentile_abs = 0;      // the chosen percentile of |value|
};

// Statistics of one component series (empty: all NaN).
SweepComponentStats sweepComponentStats(const std::vector<double>& values, double percentile);
// The p-th percentile (0..100) of `values`, linear between order statistics (Hyndman-Fan type 7).
double sweepPercentile(std::vector<double> values, double percentile);

// Position and heading of a DP run against its set-point, and thrust against its limits.
struct SweepDpStats {
  double thrust_utilisation[3] = {0, 0, 0};   // max |thrust| / max_thrust per DOF: surge, sway (vessel frame), yaw
  double max_position_error_m = 0;            // max horizontal distance of the CoG from the set-point [m]
  double max_heading_error_rad = 0;           // max |heading - set-point heading|, wrapped to [-pi, pi] [rad]
};

// From the thrust (world frame), position and attitude series of a result (rows x 3 each).
SweepDpStats sweepDpStats(const std::vector<double>& thrust_force_N, const std::vector<double>& thrust_torque_Nm,
                          const std::vector<double>& position_m, const std::vector<double>& rpy_rad,
                          const double setpoint[3], const double max_thrust[3]);

struct SweepSummaryCounts {
  std::int64_t ok = 0, failed = 0, not_run = 0;
};

// Reads every run folder of `plan` below `out_dir` and writes summary.h5 and summary.csv there.
SweepSummaryCounts writeSweepSummary(const SweepPlan& plan, const std::string& out_dir);

}  // namespace icetank
