#include "cpu/guide_aov.h"

#include <cmath>

#include "shared/rng.h"

namespace hollow {
namespace {

// Neighbouring node ids get unrelated, never-black colours.
glm::vec3 nodeColour(std::uint32_t node) {
    glm::uvec4 h = gpu::pcg4d(glm::uvec4(node, 0x9e3779b9u, 0u, 0u));
    return 0.15f + 0.85f * glm::vec3(h.x >> 8, h.y >> 8, h.z >> 8) / float(1u << 24);
}

glm::vec3 aovValue(GuideAov aov, const PrimaryGuide& g) {
    if (g.node == HOLLOW_INVALID_INDEX) {
        return glm::vec3(0.0f);  // camera ray missed, or no skeleton node near the hit
    }
    switch (aov) {
    case GuideAov::Importance:
        return glm::length(g.axis) > 0.0f ? 0.5f * (g.axis + 1.0f) : glm::vec3(0.0f);
    case GuideAov::Node:
        return nodeColour(g.node);
    case GuideAov::Probability:
        return glm::vec3(g.probability);
    case GuideAov::Exponent:
        return glm::vec3(g.exponent > 0.0f ? std::log2(g.exponent) / 5.0f : 0.0f);
    }
    return glm::vec3(0.0f);
}

}  // namespace

std::optional<GuideAov> parseGuideAov(const std::string& name) {
    for (GuideAov aov : {GuideAov::Importance, GuideAov::Node, GuideAov::Probability, GuideAov::Exponent}) {
        if (name == guideAovName(aov)) {
            return aov;
        }
    }
    return std::nullopt;
}

const char* guideAovName(GuideAov aov) {
    switch (aov) {
    case GuideAov::Importance: return "importance";
    case GuideAov::Node: return "node";
    case GuideAov::Probability: return "c";
    case GuideAov::Exponent: return "s";
    }
    return "";
}

Image guideAovImage(GuideAov aov, const std::vector<PrimaryGuide>& guides, std::uint32_t width, std::uint32_t height) {
    Image image;
    image.width = width;
    image.height = height;
    image.pixels.reserve(guides.size());
    for (const PrimaryGuide& g : guides) {
        image.pixels.push_back(aovValue(aov, g));
    }
    return image;
}

std::string guideAovPath(const std::string& output, GuideAov aov) { return besideImage(output, guideAovName(aov)); }

}  // namespace hollow
