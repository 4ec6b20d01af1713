#include "film/render_key.h"

#include "scene/content_hash.h"

namespace hollow {
namespace {

template <typename T>
void hashVector(Hash& h, const std::vector<T>& v) {
    h.value(std::uint64_t(v.size()));
    h.bytes(v.data(), v.size() * sizeof(T));
}

}  // namespace

std::uint64_t renderKey(const SceneTables& t, const IntegratorSettings& settings) {
    Hash h;
    hashVector(h, t.triangles);
    hashVector(h, t.shading);
    hashVector(h, t.materials);
    hashVector(h, t.lights);
    hashVector(h, t.textures);
    hashVector(h, t.texels);
    hashVector(h, t.environmentRadiance);
    h.value(makeFrameUniforms(settings, t.lightSummary));
    hashVector(h, frameWindows(settings, t.lightSummary));
    h.value(settings.rouletteDepth);
    if (settings.guided()) {
        hashVector(h, settings.guide.skeleton->importance.points);
    }
    return h.result();
}

}  // namespace hollow
