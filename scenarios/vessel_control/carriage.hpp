#pragma once
// The towing carriage's speed (Metrikin Sec. 4.2; issue 17, item 3). A model basin's carriage runs at the
// towing speed and brakes at the end of the run; stopping it in one time step, as the paper's simulator does,
// asks the joint for the vessel's whole momentum in one step, a spike of m v / dt (-45.6 kN, about 30 times
// the 1:40 model's weight, in the default run) that then dominates every statistic of the joint channels.
// Here the carriage brakes at the constant deceleration v / <stop_time_s> so that it comes to rest at
// <distance_m>: the joint force while braking is then bounded by m v / stop_time_s plus the resistance.
#include "kernels/types/scenario.hpp"

namespace icetank {

// The carriage speed [m/s] for the next step of dt_s, given the distance towed so far and the present speed:
// the towing speed before the braking point (TowingSpec::brakingStart_m), then reduced by (v / stop_time_s) dt
// per step down to 0.
double carriageSpeedNext_mps(const TowingSpec& towing, double towed_m, double speed_mps, double dt_s);

}  // namespace icetank
