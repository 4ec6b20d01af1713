// A guide field trained on synthetic records, for the tests of its sampling and learning: one root over
// the unit cube, records whose directions pile up in a cone, as the light through a doorway would.
#pragma once
#include <random>
#include <vector>

#include "guide/guide_field.h"
#include "shared/equal_area.h"

namespace hollow::test {

inline const glm::vec3 kRecordCone = glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f));

// A direction uniform in solid angle within the cone of axis and cos(half angle) cosHalf.
inline glm::vec3 directionInCone(glm::vec3 axis, float cosHalf, float u1, float u2) {
    glm::vec3 t, b;
    gpu::orthonormalBasis(axis, t, b);
    const float z = 1.0f - u1 * (1.0f - cosHalf), phi = 2.0f * HOLLOW_PI * u2;
    const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return s * std::cos(phi) * t + s * std::sin(phi) * b + z * axis;
}

// Records of vertices at positions[i]; a record names only its leaf, which placeInLeaves finds.
struct SyntheticRecords {
    std::vector<glm::vec3> positions;
    std::vector<gpu::GuideFieldRecord> records;
};

// `count` records at uniform positions in the unit cube: 70 % of directions within 25 degrees of
// kRecordCone, the rest uniform over the sphere.
inline SyntheticRecords syntheticRecords(std::size_t count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const float cosHalf = std::cos(glm::radians(25.0f));
    SyntheticRecords s;
    for (std::size_t i = 0; i < count; ++i) {
        gpu::GuideFieldRecord r{};
        s.positions.push_back(glm::vec3(unit(rng), unit(rng), unit(rng)));
        const bool inCone = unit(rng) < 0.7f;
        const float u1 = unit(rng), u2 = unit(rng);
        r.direction = inCone ? directionInCone(kRecordCone, cosHalf, u1, u2) : gpu::squareToDirection(glm::vec2(u1, u2));
        r.radiance = 1.0f;
        r.mixturePdf = r.guidePdf = r.bsdfPdf = 0.25f * HOLLOW_INV_PI;
        r.bsdfCosine = 0.5f;
        s.records.push_back(r);
    }
    return s;
}

// Each record names the leaf of `field` (entered at 0) its position lies in, as the backends' records do.
inline void placeInLeaves(const GuideField& field, SyntheticRecords& s) {
    for (std::size_t i = 0; i < s.records.size(); ++i) s.records[i].leaf = field.leafAt(0, s.positions[i]);
}

// A root's portal: the rectangle corner + u edgeU + v edgeV, u and v in [0, 1], at the prior's share.
inline gpu::GuidePortal rootPortal(glm::vec3 corner, glm::vec3 edgeU, glm::vec3 edgeV) {
    gpu::GuidePortal portal{};
    portal.corner = corner;
    portal.edgeU = edgeU;
    portal.edgeV = edgeV;
    portal.share = kPriorPortalShare;
    return portal;
}

inline std::vector<FieldRoot> unitCubeRoot() { return {FieldRoot{glm::vec3(0.0f), glm::vec3(1.0f), FieldPrior{}, gpu::GuidePortal{}}}; }

// A field after `passes` passes of `perPass` synthetic records each.
inline GuideField trainedField(std::uint32_t passes, std::size_t perPass, const GuideFieldOptions& options = {}) {
    GuideField field(unitCubeRoot(), options);
    for (std::uint32_t p = 0; p < passes; ++p) {
        SyntheticRecords s = syntheticRecords(perPass, 100 + p);
        placeInLeaves(field, s);
        field.add(s.records.data(), s.records.size());
        field.endPass();
    }
    return field;
}

}  // namespace hollow::test
