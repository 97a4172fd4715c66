#include "collision/detail/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>

namespace icetank::detail {

namespace {

const char* errorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognised error code";
}

// Point-query callback: every primitive whose bounds the BVH could not cull lands here. We only collect the
// index; the exact test is the caller's (in double precision).
bool collectPrimitive(RTCPointQueryFunctionArguments* args) {
  auto* out = static_cast<std::vector<std::uint32_t>*>(args->userPtr);
  out->push_back(args->primID);
  return false;   // the query radius is unchanged
}

}  // namespace

EmbreeDevice::EmbreeDevice() {
  device_ = reinterpret_cast<RTCDeviceTy*>(rtcNewDevice(nullptr));
  if (device_ == nullptr) {
    throw EmbreeError(std::string("Embree: rtcNewDevice failed (") + errorName(rtcGetDeviceError(nullptr)) + ")");
  }
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(reinterpret_cast<RTCDevice>(device_)); }

void EmbreeDevice::check(const char* what) const {
  const RTCError code = rtcGetDeviceError(reinterpret_cast<RTCDevice>(device_));
  if (code != RTC_ERROR_NONE) throw EmbreeError(std::string("Embree: ") + what + " failed (" + errorName(code) + ")");
}

EmbreeTriangleScene::EmbreeTriangleScene(std::shared_ptr<const EmbreeDevice> device,
                                         const std::vector<Eigen::Vector3d>& vertices_m,
                                         const std::vector<std::array<std::uint32_t, 3>>& triangles)
    : device_(std::move(device)) {
  if (!device_) throw EmbreeError("Embree: a triangle scene needs a device");
  if (triangles.empty()) throw EmbreeError("Embree: a triangle scene needs at least one triangle");
  const RTCDevice dev = reinterpret_cast<RTCDevice>(device_->handle());
  RTCScene scene = rtcNewScene(dev);
  device_->check("rtcNewScene");
  scene_ = reinterpret_cast<RTCSceneTy*>(scene);
  // The scene is built once and queried by many threads: favour a high-quality, robust BVH.
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);

  RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  device_->check("rtcNewGeometry");
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), vertices_m.size()));
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                           3 * sizeof(unsigned), triangles.size()));
  if (v == nullptr || t == nullptr) {
    rtcReleaseGeometry(geom);
    device_->check("rtcSetNewGeometryBuffer");
    throw EmbreeError("Embree: rtcSetNewGeometryBuffer returned no memory");
  }
  for (std::size_t i = 0; i < vertices_m.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(vertices_m[i][k]);
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      if (triangles[f][k] >= vertices_m.size()) {
        rtcReleaseGeometry(geom);
        throw EmbreeError("Embree: triangle " + std::to_string(f) + " refers to a vertex that does not exist");
      }
      t[3 * f + k] = triangles[f][k];
    }
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(scene, geom, 0);
  rtcReleaseGeometry(geom);   // the scene holds its own reference
  device_->check("attaching the hull geometry");
  rtcCommitScene(scene);
  device_->check("rtcCommitScene (BVH build)");
}

EmbreeTriangleScene::~EmbreeTriangleScene() {
  if (scene_ != nullptr) rtcReleaseScene(reinterpret_cast<RTCScene>(scene_));
}

void EmbreeTriangleScene::trianglesNearSphere(const Eigen::Vector3d& center_m, double radius_m,
                                              std::vector<std::uint32_t>& out) const {
  RTC_ALIGN(16) RTCPointQuery query;
  query.x = static_cast<float>(center_m.x());
  query.y = static_cast<float>(center_m.y());
  query.z = static_cast<float>(center_m.z());
  query.time = 0.0f;
  // Round the radius up so that the single-precision culling never drops a triangle the double test keeps.
  const double r = std::isfinite(radius_m) ? radius_m : static_cast<double>(std::numeric_limits<float>::max());
  query.radius = std::nextafter(static_cast<float>(r), std::numeric_limits<float>::infinity());
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(reinterpret_cast<RTCScene>(scene_), &query, &context, &collectPrimitive, &out);
}

}  // namespace icetank::detail
