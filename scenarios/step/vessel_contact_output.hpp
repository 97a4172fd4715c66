#pragma once
// The vessel's contacts of a step as an output record (kernels/types/step_record.hpp VesselContactRecord; issue 17,
// item 2), taken right after the solve, before fracture renumbers the floes, so that the floe ids are the
// ids of the floes that were touched.
#include "collision/contacts.hpp"
#include "kernels/types/step_record.hpp"
#include "kernels/world/world.hpp"

namespace icetank {

// Every contact with the vessel, in contact order; forces are the step's impulses / dt_s.
VesselContactRecord collectVesselContacts(const World& world, const ContactBuffers& contacts, double dt_s);

}  // namespace icetank
