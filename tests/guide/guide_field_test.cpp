// How the guide field learns (guide/guide_field.h): the prior guides before any record, leaves split
// where records pile up and stay within the memory bound, each leaf picks its guide probability by its
// records' second moments, and the result does not depend on the thread count.
#include <algorithm>
#include <cstring>
#include <utility>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "cpu/scene_binding.h"
#include "guide/field_roots.h"
#include "guide/trained_field.h"
#include "scene/scene_descriptor.h"
#include "shared/guide_portal.h"
#include "shared/path_vertex.h"

namespace hollow::test {
namespace {

float fieldPdf(const GuideField& field, glm::vec3 p, glm::vec3 n, glm::vec3 w) {
    BoundScene scene{nullptr, nullptr, nullptr, nullptr, &field};
    SceneBinding binding(scene);
    return gpu::guideQuadtreePdf(field.spatialNodes()[field.leafAt(0, p)].child, n, w);
}

TEST(GuideField, ThePriorGuidesBeforeAnyRecord) {
    const glm::vec3 down(0.0f, 0.0f, -1.0f);
    FieldPrior prior{{PriorCone{down, std::cos(glm::radians(20.0f)), 0.8f}}, 0.2f};
    GuideField field({FieldRoot{glm::vec3(0.0f), glm::vec3(1.0f), prior, gpu::GuidePortal{}}}, {});
    const float uniform = 0.25f * HOLLOW_INV_PI;
    // A surface seeing both the cone and the side direction.
    const glm::vec3 n = glm::normalize(glm::vec3(0.6f, 0.0f, -0.8f)), side(1.0f, 0.0f, 0.0f);
    EXPECT_GT(fieldPdf(field, glm::vec3(0.5f), n, down), 5.0f * uniform);
    EXPECT_GT(fieldPdf(field, glm::vec3(0.5f), n, down), 10.0f * fieldPdf(field, glm::vec3(0.5f), n, side));
}

// A portal's density projects a point onto its edges (guide_portal.h), right only for a rectangle: a
// parallelogram portal would be drawn by one density and weighed by another, so the field refuses it.
TEST(GuideField, RefusesAPortalWhoseEdgesAreNotAtRightAngles) {
    const gpu::GuidePortal square = rootPortal(glm::vec3(0.0f, 0.0f, 3.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_NO_THROW(GuideField({FieldRoot{glm::vec3(0.0f), glm::vec3(1.0f), FieldPrior{}, square}}, {}));
    const gpu::GuidePortal slanted = rootPortal(glm::vec3(0.0f, 0.0f, 3.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.5f, 1.0f, 0.0f));
    EXPECT_THROW(GuideField({FieldRoot{glm::vec3(0.0f), glm::vec3(1.0f), FieldPrior{}, slanted}}, {}), std::invalid_argument);
}

TEST(GuideField, LeavesSplitWhereRecordsPileUpAndKernelsFindThem) {
    GuideFieldOptions options;
    options.spatialSplitRecords = 1000.0f;
    // A leaf splits past 1000 sqrt(2^pass) records, and its halves (each taken to hold half) again: the
    // first pass's 20000 records make 32 leaves of 625, and later passes, 625 a leaf, split none.
    GuideField field = trainedField(3, 20000, options);
    EXPECT_EQ(field.leafCount(), 32u);
    BoundScene scene{nullptr, nullptr, nullptr, nullptr, &field};
    SceneBinding binding(scene);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        glm::vec3 p(unit(rng), unit(rng), unit(rng));
        ASSERT_EQ(gpu::guideFieldLeaf(0, p), field.leafAt(0, p));
    }
}

TEST(GuideField, StaysWithinItsMemoryBound) {
    GuideFieldOptions options;
    options.spatialSplitRecords = 10.0f;  // every leaf wants to split, every pass
    options.maxBytes = std::size_t(256) << 10;
    GuideField field = trainedField(8, 20000, options);
    EXPECT_LE(field.bytes(), options.maxBytes);
    EXPECT_GT(field.leafCount(), 2u) << "the bound must be what stopped the splitting";
}

TEST(GuideField, SameFieldWhateverTheThreadCount) {
    auto trainWith = [](int threads) {
        tbb::task_arena arena(threads);
        return arena.execute([] { return trainedField(3, 40000); });
    };
    GuideField one = trainWith(1), two = trainWith(2);
    ASSERT_EQ(one.quadNodes().size(), two.quadNodes().size());
    ASSERT_EQ(one.spatialNodes().size(), two.spatialNodes().size());
    EXPECT_EQ(std::memcmp(one.quadNodes().data(), two.quadNodes().data(), one.quadNodes().size() * sizeof(gpu::GuideQuadNode)), 0);
    EXPECT_EQ(std::memcmp(one.spatialNodes().data(), two.spatialNodes().data(),
                          one.spatialNodes().size() * sizeof(gpu::GuideSpatialNode)), 0);
}

// A pass of records all at the centre, each from within 15 degrees of one of `axes` in turn, drawn
// uniformly.
void learnPassFrom(GuideField& field, const std::vector<glm::vec3>& axes, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<gpu::GuideFieldRecord> records;
    for (int i = 0; i < count; ++i) {
        gpu::GuideFieldRecord r{};
        r.leaf = field.leafAt(0, glm::vec3(0.5f));
        r.direction = directionInCone(axes[std::size_t(i) % axes.size()], std::cos(glm::radians(15.0f)), unit(rng), unit(rng));
        r.radiance = 1.0f;
        r.mixturePdf = r.guidePdf = r.bsdfPdf = 0.25f * HOLLOW_INV_PI;
        r.bsdfCosine = 1.0f;
        records.push_back(r);
    }
    field.add(records.data(), records.size());
    field.endPass();
}

// Each pass's records are added to what the field learned before: once its quadtree resolves two
// cones of light, a pass lit from one and then a pass lit from the other leave it guiding to both
// alike (had the last pass replaced the distribution, the first cone would keep only the prior's
// uniform share).
TEST(GuideField, EveryPassesRecordsCountAlike) {
    const glm::vec3 a = glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f)), b = glm::normalize(glm::vec3(-0.6f, 0.2f, 0.7f));
    GuideField field(unitCubeRoot(), {});
    for (unsigned pass = 0; pass < 4; ++pass) learnPassFrom(field, {a, b}, 4000, pass);
    learnPassFrom(field, {a}, 4000, 10);
    learnPassFrom(field, {b}, 4000, 11);
    const glm::vec3 n = glm::normalize(a + b), p(0.5f);  // both cones at the same cosine
    const float pa = fieldPdf(field, p, n, a), pb = fieldPdf(field, p, n, b);
    EXPECT_GT(pa, 0.67f * pb);
    EXPECT_LT(pa, 1.5f * pb);
    EXPECT_GT(pa, 10.0f * fieldPdf(field, p, n, n)) << "between the cones: the prior's share alone";
}

// A pass that kept one record in four, each weighed 4 (shared/field_record_share.h), learns what the pass
// of all four would have: here the same records four times, so the same splits, L_o and distribution.
TEST(GuideField, AWeightedRecordCountsAsThatManyRecords) {
    GuideFieldOptions options;
    options.spatialSplitRecords = 3000.0f;  // 4000 records split the leaf, 1000 would not
    std::vector<gpu::GuideFieldRecord> records;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const glm::vec3 axis = glm::normalize(glm::vec3(0.2f, 0.3f, 0.9f));
    for (int i = 0; i < 1000; ++i) {
        gpu::GuideFieldRecord r{};
        r.leaf = 0;
        r.direction = directionInCone(axis, std::cos(glm::radians(15.0f)), unit(rng), unit(rng));
        r.radiance = 0.5f + unit(rng);
        r.outgoing = 2.0f * r.radiance;
        r.direct = 0.25f;
        // Drawn half from a guide that covers the cone: a clear c (0.7), not a tie that rounding decides.
        r.guidePdf = 1.0f / (2.0f * HOLLOW_PI * (1.0f - std::cos(glm::radians(15.0f))));
        r.bsdfPdf = 0.25f * HOLLOW_INV_PI;
        r.mixturePdf = 0.5f * r.guidePdf + 0.5f * r.bsdfPdf;
        r.bsdfCosine = 1.0f;
        records.push_back(r);
    }
    GuideField weighed(unitCubeRoot(), options), repeated(unitCubeRoot(), options);
    weighed.add(records.data(), records.size(), 4.0);
    for (int k = 0; k < 4; ++k) repeated.add(records.data(), records.size());
    weighed.endPass();
    repeated.endPass();
    ASSERT_EQ(weighed.leafCount(), 2u);
    ASSERT_EQ(repeated.leafCount(), 2u);
    for (const glm::vec3 p : {glm::vec3(0.25f), glm::vec3(0.75f)}) {
        const gpu::GuideSpatialNode& a = weighed.spatialNodes()[weighed.leafAt(0, p)];
        const gpu::GuideSpatialNode& b = repeated.spatialNodes()[repeated.leafAt(0, p)];
        EXPECT_NEAR(a.outgoingRadiance, b.outgoingRadiance, 1e-5f * b.outgoingRadiance);
        EXPECT_NEAR(a.directRadiance, b.directRadiance, 1e-5f * b.directRadiance);
        EXPECT_EQ(a.guideProbability, b.guideProbability);
        const glm::vec3 n = axis;
        for (const glm::vec3 w : {axis, glm::normalize(glm::vec3(1.0f, 0.0f, 0.3f))}) {
            EXPECT_NEAR(fieldPdf(weighed, p, n, w), fieldPdf(repeated, p, n, w), 1e-4f * fieldPdf(repeated, p, n, w));
        }
    }
}

// Records of an integrand that is 1 + background inside a cone around `light` and background elsewhere,
// drawn with c = 0.5 from a guide uniform over a cone around `guided` and a uniform "BSDF"; the c the
// leaf learns.
float learnedProbability(glm::vec3 light, glm::vec3 guided, float background = 0.0f) {
    const float cosHalf = std::cos(glm::radians(15.0f));
    const float coneSolidAngle = 2.0f * HOLLOW_PI * (1.0f - cosHalf), uniform = 0.25f * HOLLOW_INV_PI;
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<gpu::GuideFieldRecord> records;
    for (int i = 0; i < 4000; ++i) {
        const bool fromGuide = unit(rng) < 0.5f;
        const float u1 = unit(rng), u2 = unit(rng);
        glm::vec3 w = fromGuide ? directionInCone(guided, cosHalf, u1, u2) : gpu::squareToDirection(glm::vec2(u1, u2));
        gpu::GuideFieldRecord r{};
        r.direction = w;
        r.guidePdf = glm::dot(w, guided) >= cosHalf ? 1.0f / coneSolidAngle : 0.0f;
        r.bsdfPdf = uniform;
        r.mixturePdf = 0.5f * r.guidePdf + 0.5f * r.bsdfPdf;
        r.radiance = background + (glm::dot(w, light) >= cosHalf ? 1.0f : 0.0f);
        r.bsdfCosine = 1.0f;
        records.push_back(r);
    }
    GuideField field(unitCubeRoot(), {});
    for (gpu::GuideFieldRecord& r : records) r.leaf = field.leafAt(0, glm::vec3(0.5f));  // all at the centre
    field.add(records.data(), records.size());
    field.endPass();
    return field.spatialNodes()[field.leafAt(0, glm::vec3(0.5f))].guideProbability;
}

// The largest c when the guide covers the light, and c = 0 when it misses it.
TEST(GuideField, EachLeafLearnsWhetherGuidingPays) {
    const glm::vec3 up(0.0f, 0.0f, 1.0f), side(1.0f, 0.0f, 0.0f);
    EXPECT_EQ(learnedProbability(up, up), kGuideProbabilityCandidates.back());
    EXPECT_EQ(learnedProbability(up, side), 0.0f);
}

// Over a background of 0.2, guiding the cone cuts the second moment to 0.74 of the BSDF's at best (c =
// 0.1, computed in closed form; 0.90 at c = 0.3, 2.1 at c = 0.7): the leaf takes that small c.
TEST(GuideField, AWeakGuideGetsASmallShare) {
    const glm::vec3 up(0.0f, 0.0f, 1.0f);
    EXPECT_EQ(learnedProbability(up, up, 0.2f), 0.1f);
}

// Records drawn with c = 0.5 and portal share 0.5 from a leaf whose root has a small portal straight
// above the vertex, a quadtree uniform except, where `quadCone` is set, a 15-degree cone around it, and a
// uniform "BSDF"; radiance 1 in the directions `lit` says. What the leaf learns: its (c, q).
std::pair<float, float> learnedShares(bool quadCone, glm::vec3 coneAxis, bool (*lit)(const gpu::GuidePortal&, glm::vec3, glm::vec3)) {
    const glm::vec3 p(0.5f);
    const gpu::GuidePortal portal = rootPortal(glm::vec3(0.4f, 0.4f, 3.0f), glm::vec3(0.2f, 0.0f, 0.0f), glm::vec3(0.0f, 0.2f, 0.0f));
    const float cosHalf = std::cos(glm::radians(15.0f));
    const float coneSolidAngle = 2.0f * HOLLOW_PI * (1.0f - cosHalf), uniform = 0.25f * HOLLOW_INV_PI;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    GuideField field({FieldRoot{glm::vec3(0.0f), glm::vec3(1.0f), FieldPrior{}, portal}}, {});
    std::vector<gpu::GuideFieldRecord> records;
    for (int i = 0; i < 4000; ++i) {
        const float pick = unit(rng), u1 = unit(rng), u2 = unit(rng);
        glm::vec3 w;
        float portalPdf = 0.0f;
        if (pick < 0.25f) {
            gpu::samplePortal(portal, p, glm::vec2(u1, u2), w, portalPdf);
        } else if (pick < 0.5f && quadCone) {
            w = directionInCone(coneAxis, cosHalf, u1, u2);
        } else {
            w = gpu::squareToDirection(glm::vec2(u1, u2));
        }
        gpu::GuideFieldRecord r{};
        r.leaf = field.leafAt(0, p);
        r.direction = w;
        r.portalPdf = gpu::portalPdf(portal, p, w);
        r.guidePdf = quadCone ? (glm::dot(w, coneAxis) >= cosHalf ? 1.0f / coneSolidAngle : 0.0f) : uniform;
        r.bsdfPdf = uniform;
        r.mixturePdf = 0.5f * r.bsdfPdf + 0.5f * (0.5f * r.guidePdf + 0.5f * r.portalPdf);
        r.radiance = lit(portal, p, w) ? 1.0f : 0.0f;
        r.bsdfCosine = 1.0f;
        records.push_back(r);
    }
    field.add(records.data(), records.size());
    field.endPass();
    const gpu::GuideSpatialNode& leaf = field.spatialNodes()[field.leafAt(0, p)];
    return {leaf.guideProbability, leaf.portal.share};
}

// Light that comes only through the portal makes the leaf draw the portal as much as it may; light from
// a cone the quadtree covers, beside the portal, turns the portal off and keeps the quadtree.
TEST(GuideField, EachLeafLearnsItsPortalsShare) {
    auto throughPortal = [](const gpu::GuidePortal& q, glm::vec3 p, glm::vec3 w) { return gpu::portalPdf(q, p, w) > 0.0f; };
    auto fromTheSide = [](const gpu::GuidePortal&, glm::vec3, glm::vec3 w) {
        return glm::dot(w, glm::vec3(1.0f, 0.0f, 0.0f)) >= std::cos(glm::radians(15.0f));
    };
    const auto [cPortal, qPortal] = learnedShares(false, glm::vec3(0.0f, 0.0f, 1.0f), throughPortal);
    EXPECT_EQ(cPortal, kGuideProbabilityCandidates.back());
    EXPECT_EQ(qPortal, kPortalShareCandidates.back());
    const auto [cSide, qSide] = learnedShares(true, glm::vec3(1.0f, 0.0f, 0.0f), fromTheSide);
    EXPECT_EQ(cSide, kGuideProbabilityCandidates.back());
    EXPECT_EQ(qSide, 0.0f);
}

// One pass of records from a vertex at p, normal +z, drawn as the render draws them (path_vertex.h): the
// leaf's guide with its probability c, else a uniform "BSDF"; radiance 1 in the directions `lit` says.
void passOfDrawnRecords(GuideField& field, glm::vec3 p, bool (*lit)(glm::vec3), unsigned seed) {
    BoundScene scene{nullptr, nullptr, nullptr, nullptr, &field};
    SceneBinding binding(scene);
    gpu::GuideWorkItem guide{};
    guide.axis = glm::vec3(0.0f, 0.0f, 1.0f);
    guide.fieldLeaf = field.leafAt(0, p);
    const float c = field.spatialNodes()[guide.fieldLeaf].guideProbability, uniform = 0.25f * HOLLOW_INV_PI;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<gpu::GuideFieldRecord> records;
    for (int i = 0; i < 20000; ++i) {
        const float pick = unit(rng), u1 = unit(rng), u2 = unit(rng), u3 = unit(rng);
        glm::vec3 w;
        gpu::GuideDensity d;
        const bool draw = pick < c;
        w = gpu::squareToDirection(glm::vec2(u1, u2));
        if (!gpu::guideStep(guide, p, draw, pick / c, glm::vec3(u1, u2, u3), w, d)) continue;
        gpu::GuideFieldRecord r{};
        r.leaf = guide.fieldLeaf;
        r.direction = w;
        r.guidePdf = d.quadtree;
        r.portalPdf = d.portal;
        r.bsdfPdf = uniform;
        r.mixturePdf = c * d.guide + (1.0f - c) * uniform;
        r.radiance = lit(w) ? 1.0f : 0.0f;
        r.bsdfCosine = 1.0f;
        records.push_back(r);
    }
    field.add(records.data(), records.size());
    field.endPass();
}

// A leaf that turned its portal off (q = 0) while the light came from beside it takes the portal up
// again once the light comes through it: its vertices still report the portal's density, q > 0 or not.
TEST(GuideField, ALeafThatDroppedItsPortalTakesItUpAgain) {
    const glm::vec3 p(0.5f);
    const gpu::GuidePortal portal = rootPortal(glm::vec3(0.0f, 0.0f, 3.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    GuideField field({FieldRoot{glm::vec3(0.0f), glm::vec3(1.0f), FieldPrior{}, portal}}, {});
    auto fromTheSide = [](glm::vec3 w) {
        return glm::dot(w, glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f))) >= std::cos(glm::radians(15.0f));
    };
    auto upward = [](glm::vec3 w) { return glm::dot(w, glm::vec3(0.0f, 0.0f, 1.0f)) >= std::cos(glm::radians(12.0f)); };
    passOfDrawnRecords(field, p, fromTheSide, 1);
    passOfDrawnRecords(field, p, fromTheSide, 2);
    const gpu::GuideSpatialNode& dropped = field.spatialNodes()[field.leafAt(0, p)];
    ASSERT_GT(dropped.guideProbability, 0.0f) << "the side light must be worth guiding toward";
    ASSERT_EQ(dropped.portal.share, 0.0f) << "light from beside the portal must turn it off";
    passOfDrawnRecords(field, p, upward, 3);
    passOfDrawnRecords(field, p, upward, 4);
    EXPECT_GT(field.spatialNodes()[field.leafAt(0, p)].portal.share, 0.0f);
}

// A skeleton of more nodes than roots: every node leads to one root, roots hold whole runs of nodes and
// mix their priors, and the kernels' walk from a node finds the host's leaf of the node's root.
TEST(FieldRoots, ManyNodesAreGroupedIntoFewRoots) {
    SkeletonOptions o;
    o.voxelize.gridMax = 96;
    const SkeletonPrecompute k =
        precomputeSkeleton(loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/corridor-1/corridor-1.json"), o);
    const std::size_t maxRoots = 6;
    ASSERT_GT(k.graph.nodes.size(), 2 * maxRoots) << "the corridor's skeleton must have nodes enough to group";
    FieldRoots grouped = skeletonFieldRoots(k, true, maxRoots);
    ASSERT_EQ(grouped.rootOfEntry.size(), k.graph.nodes.size());
    EXPECT_LE(grouped.roots.size(), maxRoots);
    std::vector<int> members(grouped.roots.size(), 0);
    for (std::uint32_t r : grouped.rootOfEntry) {
        ASSERT_LT(r, grouped.roots.size());
        ++members[r];
    }
    for (std::size_t r = 0; r < grouped.roots.size(); ++r) {
        EXPECT_GE(members[r], 1) << "root " << r << " holds no node";
        float weight = grouped.roots[r].prior.uniformWeight;
        for (const PriorCone& c : grouped.roots[r].prior.cones) weight += c.weight;
        EXPECT_NEAR(weight, 1.0f, 1e-4f) << "root " << r << "'s prior mixes its nodes' by share";
    }
    EXPECT_GT(*std::max_element(members.begin(), members.end()), 1) << "nodes were grouped";
    EXPECT_TRUE(skeletonFieldRoots(k, true, 10000).rootOfEntry.empty()) << "few nodes: one root each";

    GuideField field(grouped, {});
    EXPECT_EQ(field.entryCount(), k.graph.nodes.size());
    BoundScene scene{nullptr, nullptr, nullptr, nullptr, &field};
    SceneBinding binding(scene);
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (std::uint32_t node = 0; node < k.graph.nodes.size(); ++node) {
        const FieldRoot& root = grouped.roots[grouped.rootOfEntry[node]];
        glm::vec3 p = root.lo + glm::vec3(unit(rng), unit(rng), unit(rng)) * (root.hi - root.lo);
        EXPECT_EQ(gpu::guideFieldLeaf(node, p), field.leafAt(node, p));
        EXPECT_EQ(field.spatialNodes()[field.leafAt(node, p)].axis, HOLLOW_GUIDE_SPATIAL_LEAF);
    }
    // The kernels find a cell's root in the field's root grid: the root its node leads to.
    gpu::FrameUniforms frame{};
    frame.skeletonSize = glm::uvec3(k.nearestNode.shape.size);
    std::size_t wrong = 0, rooted = 0;
    for (std::size_t c = 0; c < k.nearestNode.node.size(); ++c) {
        const std::uint32_t node = k.nearestNode.node[c];
        const std::uint32_t expected = node < k.graph.nodes.size() ? field.spatialNodes()[node].child : HOLLOW_INVALID_INDEX;
        rooted += expected != HOLLOW_INVALID_INDEX;
        wrong += gpu::fieldRootOfCell(frame, glm::uvec3(k.nearestNode.shape.coords(c))) != expected;
    }
    EXPECT_EQ(wrong, 0u) << "of " << k.nearestNode.node.size() << " cells";
    EXPECT_GT(rooted, 0u);
    EXPECT_GE(field.bytes(), field.rootGridWords().size() * 4) << "the field's memory counts its root grid";
}

// With next-event estimation a node that sees the light starts uniform and off, since its light is
// NEE's to sample; the others keep their cone and c = 0.5, and a grouped root starts from its nodes' c
// mixed by share. Without NEE every node guides from the start.
TEST(FieldRoots, WithNeeNodesThatSeeTheLightStartOff) {
    SkeletonOptions o;
    o.voxelize.gridMax = 96;
    const SkeletonPrecompute k =
        precomputeSkeleton(loadSceneFile(std::string(HOLLOW_SOURCE_DIR) + "/scenes/corridor-1/corridor-1.json"), o);
    const std::vector<FieldPrior> withNee = skeletonFieldPriors(k, true), without = skeletonFieldPriors(k, false);
    std::size_t lit = 0;
    for (std::size_t n = 0; n < k.graph.nodes.size(); ++n) {
        EXPECT_EQ(without[n].guideProbability, kPriorGuideProbability) << "node " << n;
        if (k.importance.seesLight[n]) {
            ++lit;
            EXPECT_EQ(withNee[n].guideProbability, 0.0f) << "node " << n;
            EXPECT_TRUE(withNee[n].cones.empty()) << "node " << n;
            EXPECT_EQ(withNee[n].uniformWeight, 1.0f) << "node " << n;
        } else {
            EXPECT_EQ(withNee[n].guideProbability, kPriorGuideProbability) << "node " << n;
            EXPECT_EQ(withNee[n].cones.size(), without[n].cones.size()) << "node " << n;
        }
    }
    ASSERT_GT(lit, 0u) << "the corridor's end sees its light";
    ASSERT_LT(lit, k.graph.nodes.size()) << "its bends hide the light from the rest";

    const FieldRoots grouped = skeletonFieldRoots(k, true, 6);
    const GuideField field(grouped, {});
    std::vector<double> cells(k.graph.nodes.size(), 0.0);
    for (std::uint32_t node : k.nearestNode.node) {
        if (node < cells.size()) cells[node] += 1.0;
    }
    std::vector<double> cSum(grouped.roots.size(), 0.0), weight(grouped.roots.size(), 0.0);
    for (std::uint32_t n = 0; n < k.graph.nodes.size(); ++n) {
        const double w = std::max(cells[n], 1.0);  // a node no cell chose counts as one cell (field_roots.cpp)
        cSum[grouped.rootOfEntry[n]] += w * withNee[n].guideProbability;
        weight[grouped.rootOfEntry[n]] += w;
    }
    for (std::uint32_t n = 0; n < k.graph.nodes.size(); ++n) {
        const std::uint32_t r = grouped.rootOfEntry[n];
        EXPECT_NEAR(grouped.roots[r].prior.guideProbability, cSum[r] / weight[r], 1e-5) << "root " << r;
        EXPECT_EQ(field.spatialNodes()[field.leafAt(n, grouped.roots[r].lo)].guideProbability,
                  grouped.roots[r].prior.guideProbability)
            << "node " << n << "'s leaf starts at its root's c";
    }
    // A root's leaf starts at its prior's c.
    FieldPrior off;
    off.guideProbability = 0.0f;
    const GuideField single({FieldRoot{glm::vec3(0.0f), glm::vec3(1.0f), off, gpu::GuidePortal{}}}, {});
    EXPECT_EQ(single.spatialNodes()[single.leafAt(0, glm::vec3(0.5f))].guideProbability, 0.0f);
}

}  // namespace
}  // namespace hollow::test
