#include "scene/embree_scene.h"

#include <limits>

#include "scene/embree_device.h"

namespace hollow {

EmbreeScene::EmbreeScene(const std::vector<glm::vec3>& positions) {
    device_ = newEmbreeDevice(nullptr);
    scene_ = rtcNewScene(device_);
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    std::size_t n = positions.size() / 3;
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
    auto* indices = static_cast<std::uint32_t*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), n));
    checkEmbreeDevice(device_, "allocating geometry buffers");
    for (std::size_t i = 0; i < 3 * n; ++i) {
        vertices[3 * i] = positions[i].x;
        vertices[3 * i + 1] = positions[i].y;
        vertices[3 * i + 2] = positions[i].z;
        indices[i] = std::uint32_t(i);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    rtcCommitScene(scene_);
    checkEmbreeDevice(device_, "building the scene");
}

EmbreeScene::~EmbreeScene() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
}

std::optional<EmbreeHit> EmbreeScene::intersect(glm::vec3 o, glm::vec3 d, float tMax) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = o.x;
    rh.ray.org_y = o.y;
    rh.ray.org_z = o.z;
    rh.ray.dir_x = d.x;
    rh.ray.dir_y = d.y;
    rh.ray.dir_z = d.z;
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = tMax;
    rh.ray.mask = 0xffffffffu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        return std::nullopt;
    }
    return EmbreeHit{rh.hit.primID, rh.ray.tfar, glm::vec2(rh.hit.u, rh.hit.v)};
}

bool EmbreeScene::occluded(glm::vec3 o, glm::vec3 d, float tMax) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = o.x;
    ray.org_y = o.y;
    ray.org_z = o.z;
    ray.dir_x = d.x;
    ray.dir_y = d.y;
    ray.dir_z = d.z;
    ray.tnear = 0.0f;
    ray.tfar = tMax;
    ray.mask = 0xffffffffu;
    rtcOccluded1(scene_, &context, &ray);
    // Embree marks an occluded ray by setting tfar to -inf.
    return ray.tfar < 0.0f;
}

bool EmbreeScene::segmentClear(glm::vec3 a, glm::vec3 b) const {
    const glm::vec3 d = b - a;
    const float length = glm::length(d);
    return length <= 0.0f || !occluded(a, d / length, length * (1.0f - 1e-4f));
}

}  // namespace hollow
