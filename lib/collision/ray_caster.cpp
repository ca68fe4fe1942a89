#include "collision/ray_caster.h"

#include <embree3/rtcore.h>

#include <limits>
#include <stdexcept>


namespace anthroplan {

/// The process's one Embree device, with a reference for the caller (environment_geometry.cpp: creating a
/// device costs milliseconds, and every link and body field has a scene of its own).
RTCDevice retain_shared_embree_device();

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<int> item_of_geometry;  // Embree geometry id -> item
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(const std::vector<TriangleMesh>& meshes) : impl_(std::make_unique<Impl>()) {
  impl_->device = retain_shared_embree_device();
  impl_->scene = rtcNewScene(impl_->device);
  for (size_t m = 0; m < meshes.size(); ++m) {
    const TriangleMesh& mesh = meshes[m];
    if (mesh.triangles.empty()) continue;
    RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh.vertices.size()));
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
      for (int a = 0; a < 3; ++a) v[3 * i + a] = static_cast<float>(mesh.vertices[i][a]);
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), mesh.triangles.size()));
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int a = 0; a < 3; ++a) idx[3 * t + a] = static_cast<unsigned>(mesh.triangles[t][a]);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(impl_->scene, g);
    rtcReleaseGeometry(g);
    if (impl_->item_of_geometry.size() <= id) impl_->item_of_geometry.resize(id + 1, -1);
    impl_->item_of_geometry[id] = static_cast<int>(m);
  }
  rtcCommitScene(impl_->scene);
}

RayCaster::~RayCaster() = default;

namespace {

RTCRay make_ray(const Vec3& o, const Vec3& d, double t_near, double t_far) {
  RTCRay r;
  r.org_x = static_cast<float>(o.x());
  r.org_y = static_cast<float>(o.y());
  r.org_z = static_cast<float>(o.z());
  r.dir_x = static_cast<float>(d.x());
  r.dir_y = static_cast<float>(d.y());
  r.dir_z = static_cast<float>(d.z());
  r.tnear = static_cast<float>(t_near);
  r.tfar = static_cast<float>(t_far);
  r.time = 0.f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return r;
}

}  // namespace

RayCaster::Hit RayCaster::cast(const Vec3& origin, const Vec3& direction, double t_near, double t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray = make_ray(origin, direction, t_near, t_far);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  Hit h;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
  h.hit = true;
  h.distance = rh.ray.tfar;
  h.item = impl_->item_of_geometry[rh.hit.geomID];
  Vec3 n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  n.normalize();
  h.normal = n.dot(direction) > 0 ? -n : n;
  return h;
}

bool RayCaster::occluded(const Vec3& origin, const Vec3& direction, double t_near, double t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = make_ray(origin, direction, t_near, t_far);
  rtcOccluded1(impl_->scene, &context, &r);
  return r.tfar < 0.f;  // Embree sets tfar to -inf on a hit
}

}  // namespace anthroplan
