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
// sorted View (binary search, callable from a kernel body through Table); duplicate keys keep the first
// contact in contact order, so the result is deterministic.
#include "collision/contacts.hpp"
#include "kernels/buffer.hpp"
#include "kernels/kernel.hpp"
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
  struct Entry {
    std::uint64_t key_a, key_b;
    std::uint32_t feature;
    std::int64_t row;   // contact row it came from: the tie-break that makes duplicates deterministic
    Impulses impulses;
  };
  // The stored entries as a kernel body reads them: the View and its length, held by value.
  struct Table {
    Buffer<Entry> entries;
    std::int64_t size = 0;
    // The impulses stored for this key, or false when there are none (std::lower_bound's bisection, written
    // out so that a device build can call it).
    ICETANK_KERNEL bool find(std::uint64_t key_a, std::uint64_t key_b, std::uint32_t feature_id, Impulses& out) const {
      std::int64_t first = 0, len = size;
      while (len > 0) {
        const std::int64_t half = len / 2;
        const Entry& e = entries(first + half);
        const bool less = e.key_a != key_a ? e.key_a < key_a : e.key_b != key_b ? e.key_b < key_b : e.feature < feature_id;
        if (less) {
          first += half + 1;
          len -= half + 1;
        } else {
          len = half;
        }
      }
      if (first == size) return false;
      const Entry& e = entries(first);
      if (e.key_a != key_a || e.key_b != key_b || e.feature != feature_id) return false;
      out = e.impulses;
      return true;
    }
  };

  // Replaces the cache by the contacts' accumulated impulses (the world must be the one they were made for,
  // before fracture compacts the floes).
  void store(const World& world, const ContactBuffers& contacts);
  // The impulses stored for this key, or false when there are none.
  bool find(std::uint64_t key_a, std::uint64_t key_b, std::uint32_t feature_id, Impulses& out) const {
    return table().find(key_a, key_b, feature_id, out);
  }
  Table table() const { return Table{entries_, size_}; }
  std::int64_t size() const { return size_; }
  void clear() { size_ = 0; }
  // Checkpoints: the stored impulses, so a restarted run warm-starts exactly as the uninterrupted one.
  void saveState(StateWriter& out) const {
    out.section("contact_cache");
    out.putArray(entries_.data(), static_cast<std::uint64_t>(size_));   // the bytes of a std::vector's putVector
  }
  void loadState(StateReader& in);

 private:
  // Grows entries_ (geometrically, contents not kept) to hold n entries.
  void reserve(std::int64_t n);
  Buffer<Entry> entries_;   // [0, size_) sorted by (key_a, key_b, feature), unique
  std::int64_t size_ = 0;
};

}  // namespace icetank
