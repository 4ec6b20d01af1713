#include "scene/environment_distribution.h"

#include <cmath>

#include "shared/sampling.h"

namespace hollow {
namespace {

double rowSine(const EnvironmentMap& map, std::uint32_t y) {
    return std::sin(HOLLOW_PI * (double(y) + 0.5) / double(map.height));
}

double rowLuminance(const EnvironmentMap& map, std::uint32_t y) {
    double sum = 0.0;
    for (std::uint32_t x = 0; x < map.width; ++x) {
        sum += gpu::luminance(map.radiance[std::size_t(y) * map.width + x]);
    }
    return sum;
}

// Appends the cumulative table of `weights` (count + 1 entries, 0 to 1); uniform where they sum to 0.
void appendCdf(const std::vector<double>& weights, std::vector<float>& out) {
    double total = 0.0;
    for (double w : weights) total += w;
    double acc = 0.0;
    out.push_back(0.0f);
    for (std::size_t i = 0; i < weights.size(); ++i) {
        acc += total > 0.0 ? weights[i] : 1.0;
        double norm = total > 0.0 ? total : double(weights.size());
        out.push_back(i + 1 == weights.size() ? 1.0f : float(acc / norm));
    }
}

}  // namespace

std::vector<float> environmentCdfTables(const EnvironmentMap& map) {
    std::vector<float> tables;
    tables.reserve(map.height + 1 + std::size_t(map.height) * (map.width + 1));
    std::vector<double> rows(map.height);
    for (std::uint32_t y = 0; y < map.height; ++y) {
        rows[y] = rowLuminance(map, y) * rowSine(map, y);
    }
    appendCdf(rows, tables);
    std::vector<double> columns(map.width);
    for (std::uint32_t y = 0; y < map.height; ++y) {
        for (std::uint32_t x = 0; x < map.width; ++x) {
            columns[x] = gpu::luminance(map.radiance[std::size_t(y) * map.width + x]);
        }
        appendCdf(columns, tables);
    }
    return tables;
}

double environmentLuminanceIntegral(const EnvironmentMap& map) {
    double sum = 0.0;
    for (std::uint32_t y = 0; y < map.height; ++y) {
        sum += rowLuminance(map, y) * rowSine(map, y);
    }
    // Each texel spans 2 pi / width x pi / height in (phi, theta).
    return sum * (2.0 * HOLLOW_PI / map.width) * (HOLLOW_PI / map.height);
}

}  // namespace hollow
