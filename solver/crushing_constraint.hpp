#pragma once
// The ice crushing constraint (Metrikin 2014, Sec. 5.2): before the solve, for every breakable floe and every
// level-ice sheet touching the vessel, the patches where the hull's section at the ice's top-face plane overlaps
// the ice, and for every contact of that ice with the vessel the upper limit of its normal impulse. The default
// (IceProperties::crushing_area_model = Contact) lets sigma_c act on the hull surface in contact with the ice,
//
//     A_contact = min(A_polygon / n_z, w h / n_h),   p_lim = dt * gamma * sigma_c * A_contact / N_contacts,
//
// (w: the patch's width along the waterline, h: ice thickness; derivation in docs/crushing.md), which is right
// for sloping and for vertical faces. The paper's limit (model Paper, kept for comparison),
//
//     p_lim = dt * gamma * sigma_c * A_polygon / max(0.05, n_polygon,z * N_contacts)        (Sec. 5.2.2)
//
// equals it while the penetration is shallow on a sloping face, but its 0.05 cut-off leaves a vertical wall
// 20 N_contacts d / h times too strong (d: penetration), the "major limitation" the paper names. Here
// n_polygon = -n_ice / |n_ice| is the patch normal pointing from the ice into the vessel (Sec. 5.2.1),
// n_z = n_polygon,z its component along the ice's top-face normal (the paper does all of Sec. 5.2 in the frame
// of the floe's top face; for a level floe this is the global Z), n_h its in-plane magnitude, gamma ~ U[0.5, 1]
// per patch, and N_contacts the number of contacts associated with the patch. After the solve,
// accumulatePatchForces sums the contact impulses of each patch into f_ice (Sec. 5.5.1) for fracture.
//
// Pipeline of apply(), each step deterministic at any thread count:
//   1. collect the vessel's ice-structure contacts, group them by ice body (sorted by handle, then contact);
//   2. in parallel over the groups (each writes its own slot): slice the hull at the ice's top face
//      (HullSlicer), clip every section loop against every convex piece of the ice (Sutherland–Hodgman, exact
//      for a convex clip region; parts touching along a piece boundary form one patch; ice that only touches
//      the hull, with no overlap of any area, is clipped again with its pieces grown by 5 nm), accumulate the
//      hull normals of the clipped edges that coincide with section edges (Alg. 5, 1e-8 m; length-weighted,
//      see docs/crushing.md), reject invalid patches, measure each patch's width along the waterline, draw
//      gamma from CounterRng(seed, CrushingGamma, step, floe id), associate every contact with the patch whose
//      vertical load point (area centroid) is nearest, and set the limit of the chosen area model; a floe whose
//      top-face plane gives no overlap at all (it touches the hull with an edge below that plane) gets one
//      limit-only edge patch of h x h instead (docs/crushing.md, "Edge contacts");
//   3. serially, in group order, append the patches to CrushingPatches and number them;
//   4. in parallel over the groups, write impulse_limit_Ns and patch_id into the contacts and switch off the
//      split-impulse position correction of breakable ice against the vessel.
#include "collision/contacts.hpp"
#include "collision/hull_slicer.hpp"
#include "kernels/types/scenario.hpp"
#include "solver/crushing_patches.hpp"

#include <cstdint>
#include <vector>

namespace icetank {

// Sec. 5.2.2 as published: the crushing limit of one contact [N s], dt gamma sigma_c A / max(0.05, n_z N);
// normal_z is n_polygon,z (unit normal from ice to hull), area_m2 the patch's plan-view area A_polygon.
double paperCrushingImpulseLimit_Ns(double dt_s, double gamma, double sigma_c_Pa, double area_m2, double normal_z,
                                    std::int32_t contact_count);

// Area [m^2] of hull surface in contact with ice of thickness h at a plane face whose unit normal (ice -> hull)
// has the component normal_z along the ice's top-face normal: min(A_polygon / n_z, w h / n_h), the first
// while the face has not cut through the thickness, the second (the full-thickness strip) once it has;
// n_z = 0 (vertical wall) gives w h, n_z = 1 (a flat bottom) gives A_polygon. width_m is w, the patch's extent
// along the waterline. Derivation in docs/crushing.md.
double crushingContactArea_m2(double polygon_area_m2, double normal_z, double width_m, double thickness_m);

// The contact model's limit of one contact [N s]: dt gamma sigma_c A_contact / N (N = 0 counts as 1).
double contactCrushingImpulseLimit_Ns(double dt_s, double gamma, double sigma_c_Pa, double contact_area_m2,
                                      std::int32_t contact_count);

// Sec. 5.2: a floe may fracture when it carries kFloeBreakable and its waterplane area exceeds
// L_breakable * h^2 (IceProperties::breakable_length_ratio).
bool isBreakableFloe(std::uint32_t flags, double area_m2, double thickness_m, double breakable_length_ratio);

// Whether a floe gets the crushing constraint: with fracture on (IceProperties::breakable) isBreakableFloe;
// with fracture off the field generators flag no floe kFloeBreakable, and the size criterion alone decides,
// because crushing is the strength limit of the ice at the contact, not a fracture mode: an engineer who
// switches fracture off still gets loads limited by sigma_c (docs/crushing.md).
bool crushesAgainstHull(std::uint32_t flags, double area_m2, double thickness_m, const IceProperties& ice);

// Key of the CrushingGamma random stream for an ice body: the stable floe id, or a reserved key per sheet.
std::uint64_t crushingGammaKey(BodyHandle ice, const World& world);

class CrushingConstraint {
 public:
  // Builds the hull slicer from vessel.fluid_mesh (std::invalid_argument when it has none or it is open).
  explicit CrushingConstraint(const RigidBody& vessel);
  ~CrushingConstraint();   // out of line: Group is complete only in the .cpp

  // Steps 1-4 above for world.vessel (nothing to do when the world has no vessel). Overwrites `out`; in
  // `contacts` it changes only the vessel's contacts with breakable ice. dt_s is the time step [s]; `ice`
  // gives L_breakable, the fracture switch (which floes crush) and the crushing area model.
  void apply(const World& world, ContactBuffers& contacts, CrushingPatches& out, const IceProperties& ice,
             double dt_s, std::uint64_t seed, std::int64_t step);

  const HullSlicer& slicer() const { return slicer_; }

 private:
  struct Group;   // one ice body touching the vessel, with its contacts and its work space
  void computeGroup(const World& world, const ContactBuffers& contacts, Group& g, double dt_s,
                    std::uint64_t seed, std::int64_t step, CrushingAreaModel model) const;
  // The limit-only patch of a floe that touches the hull only below its top-face plane (see the .cpp).
  void addEdgePatch(const ContactBuffers& contacts, Group& g) const;

  HullSlicer slicer_;
  std::vector<Group> groups_;                            // reused from step to step (keeps capacities)
  std::vector<std::pair<BodyHandle, std::int64_t>> pairs_;   // (ice, contact) of this step, sorted
};

// After the solve: force_N of every patch = sum over its contacts of the impulse the hull applied to the ice
// (normal and friction) divided by dt_s [N] (Sec. 5.5.1). Contacts with patch_id outside the list are ignored.
void accumulatePatchForces(const ContactBuffers& contacts, double dt_s, CrushingPatches& patches);

}  // namespace icetank
