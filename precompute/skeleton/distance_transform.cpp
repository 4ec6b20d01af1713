#include "skeleton/distance_transform.h"

#include <tbb/parallel_for.h>

namespace hollow {
namespace {

constexpr float kInfinity = 1e20f;

// Lower envelope of parabolas over one line of n samples f (in place).
void transformLine(float* f, std::size_t stride, int n, std::vector<float>& d, std::vector<int>& v,
                   std::vector<float>& z, std::vector<float>& copy) {
    for (int i = 0; i < n; ++i) {
        copy[std::size_t(i)] = f[std::size_t(i) * stride];
    }
    auto intersection = [&](int q, int p) {
        return ((copy[std::size_t(q)] + float(q) * float(q)) - (copy[std::size_t(p)] + float(p) * float(p))) /
               (2.0f * float(q - p));
    };
    int k = 0;
    v[0] = 0;
    z[0] = -kInfinity;
    z[1] = kInfinity;
    for (int q = 1; q < n; ++q) {
        float s = intersection(q, v[std::size_t(k)]);
        while (s <= z[std::size_t(k)]) {  // z[0] = -inf stops it at k = 0
            --k;
            s = intersection(q, v[std::size_t(k)]);
        }
        ++k;
        v[std::size_t(k)] = q;
        z[std::size_t(k)] = s;
        z[std::size_t(k) + 1] = kInfinity;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[std::size_t(k) + 1] < float(q)) {
            ++k;
        }
        int p = v[std::size_t(k)];
        d[std::size_t(q)] = float(q - p) * float(q - p) + copy[std::size_t(p)];
    }
    for (int i = 0; i < n; ++i) {
        f[std::size_t(i) * stride] = d[std::size_t(i)];
    }
}

}  // namespace

std::vector<float> squaredDistanceToSolid(const ByteGrid& voidCells) {
    const GridShape& s = voidCells.shape;
    std::vector<float> dist(s.cellCount());
    for (std::size_t i = 0; i < dist.size(); ++i) {
        dist[i] = voidCells.cells[i] ? kInfinity : 0.0f;
    }
    const glm::ivec3 n = s.size;
    const std::size_t strides[3] = {1, std::size_t(n.x), std::size_t(n.x) * std::size_t(n.y)};
    for (int axis = 0; axis < 3; ++axis) {
        int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        int len = n[axis];
        tbb::parallel_for(0, n[a2], [&](int j) {
            const std::size_t count = static_cast<std::size_t>(len);
            std::vector<float> d(count), z(count + 1), copy(count);
            std::vector<int> v(count);
            for (int i = 0; i < n[a1]; ++i) {
                std::size_t base = std::size_t(i) * strides[a1] + std::size_t(j) * strides[a2];
                transformLine(dist.data() + base, strides[axis], len, d, v, z, copy);
            }
        });
    }
    return dist;
}

}  // namespace hollow
