#include "app/skeleton_overlay.h"

#include "scene/scene_tables.h"

#include <cmath>
#include <optional>

namespace hollow {
namespace {

class Projector {
public:
    Projector(const IntegratorSettings& s, const Image& image)
        : frame_(makeFrameUniforms(s, finiteLights(0))), width_(float(image.width)), height_(float(image.height)) {}

    std::optional<glm::vec2> project(glm::vec3 p) const {
        glm::vec3 d = p - frame_.cameraPosition;
        float z = glm::dot(d, frame_.cameraForward);
        if (z <= 1e-4f) {
            return std::nullopt;
        }
        float sx = glm::dot(d, frame_.cameraRight) / (z * frame_.tanHalfFovY * frame_.aspect);
        float sy = glm::dot(d, frame_.cameraUp) / (z * frame_.tanHalfFovY);
        return glm::vec2((sx + 1.0f) * 0.5f * width_, (1.0f - sy) * 0.5f * height_);
    }

private:
    gpu::FrameUniforms frame_;
    float width_, height_;
};

void drawLine(Image& image, glm::vec2 a, glm::vec2 b, glm::vec3 colour) {
    float steps = std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)));
    if (!(steps < 1e5f)) {
        return;  // far off screen
    }
    for (float k = 0.0f; k <= steps; k += 1.0f) {
        glm::vec2 p = steps > 0.0f ? a + (b - a) * (k / steps) : a;
        int x = int(std::floor(p.x)), y = int(std::floor(p.y));
        if (x >= 0 && y >= 0 && x < int(image.width) && y < int(image.height)) {
            image.pixels[std::size_t(y) * image.width + std::size_t(x)] = colour;
        }
    }
}

}  // namespace

void drawSkeletonOverlay(Image& image, const IntegratorSettings& camera, const SkeletonGraph& graph,
                         const std::vector<glm::vec3>* importancePoints) {
    Projector proj(camera, image);
    auto segment = [&](glm::vec3 a, glm::vec3 b, glm::vec3 colour) {
        std::optional<glm::vec2> pa = proj.project(a), pb = proj.project(b);
        if (pa && pb) {
            drawLine(image, *pa, *pb, colour);
        }
    };
    if (importancePoints) {
        for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
            segment(graph.nodes[i].position, (*importancePoints)[i], glm::vec3(0.0f, 0.8f, 1.0f));
        }
    }
    for (const SkeletonEdge& e : graph.edges) {
        segment(graph.nodes[e.a].position, graph.nodes[e.b].position, glm::vec3(1.0f, 0.9f, 0.0f));
    }
}

}  // namespace hollow
