#include "skeleton/windows.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <glm/glm.hpp>

#include "shared/window.h"

namespace hollow {
namespace {

// Direction k of n spread evenly over the hemisphere around `axis` (a spiral, uniform in solid angle).
glm::vec3 hemisphereDirection(glm::vec3 axis, int k, int n) {
    const float z = 1.0f - (float(k) + 0.5f) / float(n);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = float(k) * 2.39996323f;  // the golden angle
    const glm::vec3 helper = std::abs(axis.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::vec3 t = glm::normalize(glm::cross(helper, axis));
    const glm::vec3 b = glm::cross(axis, t);
    return r * std::cos(phi) * t + r * std::sin(phi) * b + z * axis;
}

// How many of kWindowTestRays rays from the portal into the side of `normal` leave the scene: from an
// 8 x 8 grid of points over it, just off its plane, each toward its own direction.
int escapingRays(const SkeletonPortal& p, glm::vec3 normal, const EscapeTest& escapes) {
    const float offset = 1e-3f * std::max(glm::length(p.edgeU), glm::length(p.edgeV));
    int escaped = 0;
    for (int k = 0; k < kWindowTestRays; ++k) {
        const glm::vec2 uv((float(k % 8) + 0.5f) / 8.0f, (float(k / 8) + 0.5f) / 8.0f);
        const glm::vec3 origin = p.corner + uv.x * p.edgeU + uv.y * p.edgeV + offset * normal;
        escaped += escapes(origin, hemisphereDirection(normal, (k * 37) % kWindowTestRays, kWindowTestRays)) ? 1 : 0;
    }
    return escaped;
}

float area(const SkeletonPortal& p) { return glm::length(glm::cross(p.edgeU, p.edgeV)); }

}  // namespace

std::vector<SkeletonPortal> findWindows(const std::vector<SkeletonPortal>& portals, const EscapeTest& escapes,
                                        std::size_t maxWindows) {
    std::vector<SkeletonPortal> windows;
    for (SkeletonPortal p : portals) {
        if (!(area(p) > 0.0f)) continue;
        const glm::vec3 n = glm::normalize(glm::cross(p.edgeU, p.edgeV));
        const int front = escapingRays(p, n, escapes), back = escapingRays(p, -n, escapes);
        if (std::max(front, back) < kWindowMinEscapes || std::max(front, back) < 2 * std::min(front, back)) continue;
        if (back > front) std::swap(p.edgeU, p.edgeV);  // the outside on the side of edgeU x edgeV
        windows.push_back(p);
    }
    std::stable_sort(windows.begin(), windows.end(),
                     [](const SkeletonPortal& a, const SkeletonPortal& b) { return area(a) > area(b); });
    if (windows.size() > maxWindows) windows.resize(maxWindows);
    return windows;
}

float windowCoverage(const std::vector<SkeletonPortal>& windows, const std::vector<glm::vec3>& inside,
                     const EscapeTest& escapes) {
    std::vector<gpu::Window> shapes;
    for (const SkeletonPortal& w : windows) shapes.push_back(gpu::makeWindow(w.corner, w.edgeU, w.edgeV));
    std::size_t escaped = 0, throughWindows = 0;
    std::vector<gpu::Window> seen;
    for (glm::vec3 o : inside) {
        seen.clear();
        std::copy_if(shapes.begin(), shapes.end(), std::back_inserter(seen),
                     [&](const gpu::Window& w) { return gpu::windowWeight(w, o) > 0.0f; });
        // Light samples trust the windows only from where they see one from inside.
        if (seen.empty()) continue;
        auto throughWindow = [&](glm::vec3 d) {
            return std::any_of(seen.begin(), seen.end(), [&](const gpu::Window& w) { return gpu::windowRayPdf(w, o, d) > 0.0f; });
        };
        for (int k = 0; k < kWindowTestRays; ++k) {
            // Half the spiral around +y, half around -y: the whole sphere.
            const glm::vec3 axis(0.0f, k % 2 == 0 ? 1.0f : -1.0f, 0.0f);
            const glm::vec3 d = hemisphereDirection(axis, k / 2, kWindowTestRays / 2);
            if (!escapes(o, d)) continue;
            ++escaped;
            throughWindows += throughWindow(d) ? 1 : 0;
        }
    }
    return escaped == 0 ? 1.0f : float(double(throughWindows) / double(escaped));
}

}  // namespace hollow
