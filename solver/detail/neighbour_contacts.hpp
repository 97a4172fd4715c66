#pragma once
// Synthetic contacts for solver tests and benchmarks when no narrow phase is at hand: one contact per pair
// of floes whose bounding circles overlap (along the line of centres), and one per floe whose bounding circle
// overlaps the vessel's axis-aligned box in the xy plane. The geometry is approximate (circles, not the
// polygons), but the constraint graph has the shape of a real field: a few neighbours per floe and hundreds
// of floes on the vessel. Deterministic: pairs come out sorted by (a, b), from a uniform grid of cells.
#include "collision/contacts.hpp"
#include "kernels/world/world.hpp"

#include <cstdint>

namespace icetank::solver_detail {

struct NeighbourContactSettings {
  double max_depth_m = 0.05;        // depths are clamped to this (circles overlap more than polygons)
  double vessel_margin_m = 0.0;     // grow the vessel box by this
  ContactPair floe_pair = ContactPair::IceIce;
  ContactPair vessel_pair = ContactPair::IceStructure;
};

// Replaces `contacts` with the synthetic contacts of the current poses; keeps nothing from before (warm
// starting is the caller's business: a static scene gives the same contacts in the same order every step).
void makeNeighbourContacts(const World& world, ContactBuffers& contacts, const NeighbourContactSettings& settings);

}  // namespace icetank::solver_detail
