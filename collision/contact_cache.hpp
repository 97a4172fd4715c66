#pragma once
// Warm starting across steps: the accumulated impulses of the last solve, keyed by what survives a step
// (Metrikin 2014 uses Bullet's persistent manifolds; here the keys are explicit).
//
// Key of a contact: (stable key of body a, stable key of body b, feature id). Floes are keyed by
// FloeBuffers::id, because fracture compacts the buffers and shifts indices; rigid bodies by their index in
// World::bodies with the top bit set. Feature ids come from the narrow phase and stay the same while the
// same features touch (collision/detail/manifold.hpp).
//
// Use: after the solve, `cache.store(world, contacts)`; at the next step pass the cache to
// NarrowPhase::computeContacts, which copies the impulses of contacts with the same key. The entries are one
// sorted array (binary search); duplicate keys keep the first contact in contact order, so the result is
// deterministic.
#include "collision/contacts.hpp"
#include "kernels/state_stream.hpp"
#include "kernels/world/world.hpp"

#include <cstdint>
#include <vector>

namespace icetank {

// Stable key of a body for the caches: floe id, or kRigidKeyBit | body index.
std::uint64_t stableBodyKey(const World& world, BodyHandle h);

class ContactCache {
 public:
  // Impulses of one contact [N s].
  struct Impulses {
    double normal_Ns = 0, tangent1_Ns = 0, tangent2_Ns = 0;
  };

  // Replaces the cache by the contacts' accumulated impulses (the world must be the one they were made for,
  // before fracture compacts the floes).
  void store(const World& world, const ContactBuffers& contacts);
  // The impulses stored for this key, or false when there are none.
  bool find(std::uint64_t key_a, std::uint64_t key_b, std::uint32_t feature_id, Impulses& out) const;
  std::int64_t size() const { return static_cast<std::int64_t>(entries_.size()); }
  void clear() { entries_.clear(); }
  // Checkpoints: the stored impulses, so a restarted run warm-starts exactly as the uninterrupted one.
  void saveState(StateWriter& out) const {
    out.section("contact_cache");
    out.putVector(entries_);
  }
  void loadState(StateReader& in) {
    in.section("contact_cache");
    entries_ = in.getVector<Entry>();
  }

 private:
  struct Entry {
    std::uint64_t key_a, key_b;
    std::uint32_t feature;
    std::int64_t row;   // contact row it came from: the tie-break that makes duplicates deterministic
    Impulses impulses;
  };
  std::vector<Entry> entries_;
};

}  // namespace icetank
