#pragma once
// The ice crushing constraint (Metrikin 2014, Sec. 5.2): before the solve, for every breakable floe and every
// level-ice sheet touching the vessel, the patches where the hull's section at the ice's top-face plane overlaps
// the ice, and for every contact of that ice with the vessel the upper limit of its normal impulse,
//
//     p_lim = dt * gamma * sigma_c * A_polygon / max(0.05, n_polygon,z * N_contacts)        (Sec. 5.2.2)
//
// where n_polygon = -n_ice / |n_ice| is the patch normal pointing from the ice into the vessel (Sec. 5.2.1) and
// n_polygon,z its component along the ice's top-face normal (the paper does all of Sec. 5.2 in the frame of the
// floe's top face; for a level floe this is the global Z), gamma ~ U[0.5, 1] per patch, and N_contacts the
// number of contacts associated with the patch. After the solve, accumulatePatchForces sums the contact
// impulses of each patch into f_ice (Sec. 5.5.1) for fracture.
//
// Pipeline of apply(), each step deterministic at any thread count:
//   1. collect the vessel's ice-structure contacts, group them by ice body (sorted by handle, then contact);
//   2. in parallel over the groups (each writes its own slot): slice the hull at the ice's top face
//      (HullSlicer), clip every section loop against every convex piece of the ice (Sutherland–Hodgman, exact
//      for a convex clip region; parts touching along a piece boundary form one patch), accumulate the hull
//      normals of the clipped edges that coincide with section edges (Alg. 5, 1e-8 m; length-weighted, see
//      docs/crushing.md), reject invalid patches, draw gamma from CounterRng(seed, CrushingGamma, step,
//      floe id), associate every contact with the patch whose vertical load point (area centroid) is nearest;
//   3. serially, in group order, append the patches to CrushingPatches and number them;
//   4. in parallel over the groups, write impulse_limit_Ns and patch_id into the contacts and switch off the
//      split-impulse position correction of breakable ice against the vessel.
#include "collision/contacts.hpp"
#include "collision/hull_slicer.hpp"
#include "io/scenario.hpp"
#include "solver/crushing_patches.hpp"

#include <cstdint>
#include <vector>

namespace icetank {

// Sec. 5.2.2: the crushing limit of one contact [N s]; normal_z is n_polygon,z (unit normal from ice to hull).
double crushingImpulseLimit_Ns(double dt_s, double gamma, double sigma_c_Pa, double area_m2, double normal_z,
                               std::int32_t contact_count);

// Sec. 5.2: a floe crushes (and may fracture) when it carries kFloeBreakable and its waterplane area exceeds
// L_breakable * h^2 (IceProperties::breakable_length_ratio).
bool isBreakableFloe(std::uint32_t flags, double area_m2, double thickness_m, double breakable_length_ratio);

// Key of the CrushingGamma random stream for an ice body: the stable floe id, or a reserved key per sheet.
std::uint64_t crushingGammaKey(BodyHandle ice, const World& world);

class CrushingConstraint {
 public:
  // Builds the hull slicer from vessel.fluid_mesh (std::invalid_argument when it has none or it is open).
  explicit CrushingConstraint(const RigidBody& vessel);
  ~CrushingConstraint();   // out of line: Group is complete only in the .cpp

  // Steps 1-4 above for world.vessel (nothing to do when the world has no vessel). Overwrites `out`; in
  // `contacts` it changes only the vessel's contacts with breakable ice. dt_s is the time step [s].
  void apply(const World& world, ContactBuffers& contacts, CrushingPatches& out, const IceProperties& ice,
             double dt_s, std::uint64_t seed, std::int64_t step);

  const HullSlicer& slicer() const { return slicer_; }

 private:
  struct Group;   // one ice body touching the vessel, with its contacts and its work space
  void computeGroup(const World& world, const ContactBuffers& contacts, Group& g, double dt_s,
                    std::uint64_t seed, std::int64_t step) const;

  HullSlicer slicer_;
  std::vector<Group> groups_;                            // reused from step to step (keeps capacities)
  std::vector<std::pair<BodyHandle, std::int64_t>> pairs_;   // (ice, contact) of this step, sorted
};

// After the solve: force_N of every patch = sum over its contacts of the impulse the hull applied to the ice
// (normal and friction) divided by dt_s [N] (Sec. 5.5.1). Contacts with patch_id outside the list are ignored.
void accumulatePatchForces(const ContactBuffers& contacts, double dt_s, CrushingPatches& patches);

}  // namespace icetank
