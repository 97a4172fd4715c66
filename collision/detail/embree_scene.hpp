#pragma once
// The one wrapper of the Embree 3 C API in icetank (shared/STYLE.md, rule 8): a device and a static triangle
// scene, both RAII, every Embree error turned into an EmbreeError exception. Only the hull slicer uses it.
//
// Embree stores vertices in single precision, so a scene answers "which triangles may be near this point";
// callers redo every exact test in double precision on their own copy of the mesh.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

// Opaque Embree handles (the real ones live in rtcore.h, which only embree_scene.cpp includes).
struct RTCDeviceTy;
struct RTCSceneTy;

namespace icetank::detail {

// Any failure reported by Embree: device creation, buffer allocation, scene build, queries.
class EmbreeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One Embree device (its thread pool and allocator). Create once per process part and share it.
class EmbreeDevice {
 public:
  EmbreeDevice();   // rtcNewDevice with default configuration; throws EmbreeError when Embree cannot start
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDeviceTy* handle() const { return device_; }
  // Throws EmbreeError naming `what` if Embree recorded an error since the last check.
  void check(const char* what) const;

 private:
  RTCDeviceTy* device_ = nullptr;
};

// A committed, immutable BVH over one triangle geometry (geometry id 0, primitive id = triangle index).
// Queries are const and thread safe: each call has its own query context.
class EmbreeTriangleScene {
 public:
  EmbreeTriangleScene(std::shared_ptr<const EmbreeDevice> device, const std::vector<Eigen::Vector3d>& vertices_m,
                      const std::vector<std::array<std::uint32_t, 3>>& triangles);
  ~EmbreeTriangleScene();
  EmbreeTriangleScene(const EmbreeTriangleScene&) = delete;
  EmbreeTriangleScene& operator=(const EmbreeTriangleScene&) = delete;

  // Appends to `out` the index of every triangle whose (single-precision) bounds come within radius_m of
  // center_m, each once, in traversal order (callers sort). A superset of the triangles within radius_m.
  void trianglesNearSphere(const Eigen::Vector3d& center_m, double radius_m, std::vector<std::uint32_t>& out) const;

 private:
  std::shared_ptr<const EmbreeDevice> device_;
  RTCSceneTy* scene_ = nullptr;
};

}  // namespace icetank::detail
