#include "app/guide_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "shared/equal_area.h"
#include "shared/guide_portal.h"

namespace hollow {

std::optional<std::uint32_t> fieldEntryAt(const SkeletonPrecompute* skeleton, glm::vec3 p) {
    if (!skeleton) {
        return 0u;
    }
    const NearestNodeGrid& grid = skeleton->nearestNode;
    glm::ivec3 cell = grid.shape.cellOf(p);
    if (!grid.shape.contains(cell)) {
        return std::nullopt;
    }
    std::uint32_t node = grid.node[grid.shape.index(cell.x, cell.y, cell.z)];
    return node == HOLLOW_INVALID_INDEX ? std::nullopt : std::optional<std::uint32_t>(node);
}

namespace {

// The quadtree's density at s, per unit area of the square.
float squareDensity(const GuideField& field, std::uint32_t leaf, glm::vec2 s) {
    const std::vector<gpu::GuideQuadNode>& quads = field.quadNodes();
    std::uint32_t node = field.spatialNodes()[leaf].child;
    glm::vec2 lo(0.0f);
    float size = 1.0f, density = 1.0f;
    for (std::uint32_t depth = 0; depth < HOLLOW_GUIDE_MAX_QUAD_DEPTH; ++depth) {
        const gpu::GuideQuadNode& q = quads[node];
        float total = q.flux.x + q.flux.y + q.flux.z + q.flux.w;
        if (!(total > 0.0f)) {
            return 0.0f;
        }
        size *= 0.5f;
        int i = (s.x >= lo.x + size ? 1 : 0) + (s.y >= lo.y + size ? 2 : 0);
        lo += glm::vec2(float(i & 1), float(i >> 1)) * size;
        density *= 4.0f * q.flux[i] / total;
        node = q.child[i];
        if (node == 0) break;
    }
    return density;
}

// One panel's densities at pixel centres, as log(1 + d) / log(1 + largest): a narrow peak would leave
// everything else black on a linear scale (1 is the uniform density, the square's mean).
std::vector<float> panel(const GuideField& field, std::uint32_t leaf, glm::vec3 p, std::uint32_t n) {
    std::vector<float> d(std::size_t(n) * n);
    for (std::uint32_t y = 0; y < n; ++y) {
        for (std::uint32_t x = 0; x < n; ++x) {
            d[std::size_t(y) * n + x] = guideSquareDensity(field, leaf, p, (glm::vec2(x, y) + 0.5f) / float(n));
        }
    }
    float top = *std::max_element(d.begin(), d.end());
    for (float& v : d) v = top > 0.0f ? std::log1p(v) / std::log1p(top) : 0.0f;
    return d;
}

}  // namespace

float guideSquareDensity(const GuideField& field, std::uint32_t leaf, glm::vec3 p, glm::vec2 s) {
    const gpu::GuidePortal& portal = field.spatialNodes()[leaf].portal;
    const float quadtree = squareDensity(field, leaf, s);
    if (!(portal.share > 0.0f)) return quadtree;
    const float toPortal = 4.0f * HOLLOW_PI * gpu::portalPdf(portal, p, gpu::squareToDirection(s));
    return (1.0f - portal.share) * quadtree + portal.share * toPortal;
}

GuidePicture guidePicture(const GuideField& prior, const GuideField& learned, std::uint32_t entry, glm::vec3 p,
                          std::uint32_t panelSize) {
    constexpr std::uint32_t kGap = 4;
    GuidePicture g;
    g.leaf = learned.leafAt(entry, p);
    g.guideProbability = learned.spatialNodes()[g.leaf].guideProbability;
    g.outgoingRadiance = learned.spatialNodes()[g.leaf].outgoingRadiance;
    const std::vector<float> left = panel(prior, prior.leafAt(entry, p), p, panelSize);
    const std::vector<float> right = panel(learned, g.leaf, p, panelSize);
    g.image.width = 2 * panelSize + kGap;
    g.image.height = panelSize;
    g.image.pixels.assign(std::size_t(g.image.width) * panelSize, glm::vec3(0.25f));
    for (std::uint32_t y = 0; y < panelSize; ++y) {
        for (std::uint32_t x = 0; x < panelSize; ++x) {
            g.image.pixels[std::size_t(y) * g.image.width + x] = glm::vec3(left[std::size_t(y) * panelSize + x]);
            g.image.pixels[std::size_t(y) * g.image.width + panelSize + kGap + x] =
                glm::vec3(right[std::size_t(y) * panelSize + x]);
        }
    }
    return g;
}

glm::vec3 parsePoint(const std::string& flag, const std::string& text) {
    glm::vec3 p;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &p.x, &p.y, &p.z, &tail) != 3) {
        throw std::runtime_error(flag + " " + text + ": expected X,Y,Z (three numbers, world units)");
    }
    return p;
}

}  // namespace hollow
