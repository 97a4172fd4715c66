// The towing carriage's speed profile (scenarios/vessel_control/carriage.hpp).
#include "scenarios/vessel_control/carriage.hpp"

#include <algorithm>

namespace icetank {

double carriageSpeedNext_mps(const TowingSpec& t, double towed_m, double speed_mps, double dt_s) {
  if (towed_m < t.brakingStart_m()) return speed_mps;
  if (!(t.stop_time_s > 0)) return 0.0;
  // Constant deceleration a = v_tow / T: the speed falls linearly in time from v_tow to 0 over T, and the
  // distance covered while braking is v_tow T / 2 (to within one step's travel), hence the braking start.
  const double decel_mps2 = t.speed_mps / t.stop_time_s;
  return std::max(0.0, speed_mps - decel_mps2 * dt_s);
}

}  // namespace icetank
