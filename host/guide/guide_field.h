// The learned guide field (design/guiding.md section 3): spatial cells, each a binary tree of leaves
// with a directional quadtree, learned on the host from the records of the render's own paths and read
// by the kernels and the CPU backend through shared/guide_field.h.
//
// Passes: the field is fixed during a pass; records of the pass are collected into trees shaped by the
// last distribution, and at the pass's end they are added to it to make the next: every record of
// every pass counts alike (a record's L / p is unbiased whatever density drew it), so the next
// distribution is learned from about twice a pass's records. The prior is mixed in once, by its
// pseudo-count K (share K / (K + records)), where a leaf's first records arrive. Leaves split in two past c * sqrt(2^pass) records, and
// their halves again while half the records are still past it (Müller et al. 2017's S-tree rule). Each leaf also learns the mean of what its vertices sent back (L_o),
// which guided roulette weighs paths by (shared/guided_roulette.h). Every pass's samples are unbiased: the field a sample is drawn
// from depends only on earlier passes, and the estimator divides by the density it was drawn with.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "guide/directional_quadtree.h"
#include "guide/field_prior.h"
#include "skeleton/nearest_node_bricks.h"

namespace hollow {

// Below the kernels' bound on a spatial walk (guideFieldLeaf's 64 levels).
inline constexpr std::uint32_t kMaxSpatialDepth = 48;

struct GuideFieldOptions {
    float priorCount = 32.0f;          // K: the prior counts as this many records
    // A quadrant with more of its cell's flux is subdivided. Not Müller et al.'s 1 %: a leaf's
    // distribution serves every point of its box and is learned from a few thousand records, and at 1 %
    // its fine quadrants followed a few bright records and the parallax of one corner (CPU bench, 64x64,
    // 4 s x 2, with passes accumulated: corridor-1 2.42 -> 8.60x of pt+nee, corridor-2 4.85 -> 8.96x,
    // door-ajar 2.28 -> 3.39x, Sponza 0.90 -> 0.93x, sponza-sky 0.65 -> 0.75x, the rest within 2 %).
    float quadSplitFraction = 0.05f;
    std::uint32_t maxQuadDepth = HOLLOW_GUIDE_MAX_QUAD_DEPTH;
    std::uint32_t maxQuadNodes = 1024; // per leaf
    float spatialSplitRecords = 2000.0f;  // c of the S-tree rule
    std::size_t maxBytes = std::size_t(64) << 20;  // spatial and quadtree nodes and the root grid together
    double minRecordsForProbability = 256.0;  // a leaf learns c from a pass with at least this many records
    double minRecordsForOutgoing = 32.0;      // ... and its L_o (guided roulette) from at least this many
    bool directional = true;  // false: leaves learn only L_o, for guided roulette where nothing samples them
};

// The c a leaf chooses from: the one of least estimated second moment of the vertex's estimate
// (f cos L_i / mixture density) over its pass's records; a guided vertex is charged no more than an
// unguided one (render_field.h says why), the trial weighs the field's cost. 0 turns the field off
// there. Up to 0.7: a direction the field thinks dark is still drawn with at least 1 - c of the
// BSDF's density, so its weight is at most 1 / (1 - c) of the BSDF's, and that compounds over a path's
// vertices in one leaf. With 0.9 (10x a vertex) a door-ajar path bouncing in a corner of the camera's
// room reached the slit at 170000x its pixel (equal time: 0.47x of pt+nee over 5 rounds, one of them
// 0.02x); with 0.7 1.00x, and the corridors are unchanged (corridor-1 3.67 -> 3.65x, corridor-2 4.63 ->
// 4.98x); 0.5 cost corridor-1 a fifth of its samples' worth.
inline constexpr std::array<float, 5> kGuideProbabilityCandidates = {0.0f, 0.1f, 0.3f, 0.5f, 0.7f};

// The portal's share q of a leaf's guide density (guide_portal.h), learned with c from the same second
// moments; a leaf starts from kPriorPortalShare where its root has a portal.
inline constexpr std::array<float, 4> kPortalShareCandidates = {0.0f, 0.25f, 0.5f, 0.75f};
inline constexpr float kPriorPortalShare = 0.5f;

// One spatial root: its box, its prior and its portal (share 0: none; else the share its leaves start from).
struct FieldRoot {
    glm::vec3 lo, hi;
    FieldPrior prior;
    gpu::GuidePortal portal{};
    // The skeleton opening (SkeletonPortal::openingNode) the portal spans, HOLLOW_INVALID_INDEX for none
    // or the sun's patch.
    std::uint32_t portalOpening = HOLLOW_INVALID_INDEX;
    bool portalIsSunPatch = false;  // the portal is the patch the sun lights through a window (sun_patch.h)
};

// The roots, and what leads to them: entry e (a skeleton node) belongs to root rootOfEntry[e]; with no
// rootOfEntry, entry e is root e. entryCells (may be null): each cell's entry, from which a field of
// grouped entries packs the grid of each cell's root that the kernels read (rootGridWords); it need only
// live through the field's construction.
struct FieldRoots {
    std::vector<FieldRoot> roots;
    std::vector<std::uint32_t> rootOfEntry;
    const NearestNodeGrid* entryCells = nullptr;
};

class GuideField {
public:
    GuideField(FieldRoots roots, const GuideFieldOptions& options);
    GuideField(std::vector<FieldRoot> roots, const GuideFieldOptions& options)
        : GuideField(FieldRoots{std::move(roots), {}}, options) {}

    // A pass's records, in a fixed order (the result depends on it only through float sums), each
    // counting as `weight` records: where the pass kept one record in n (shared/field_record_share.h's
    // fieldRecordShare), n.
    void add(const gpu::GuideFieldRecord* records, std::size_t count, double weight = 1.0);
    // The pass's records become the distribution the next pass samples.
    void endPass();

    // What the kernels read: the entries are nodes 0 .. entries - 1 (the roots, or redirects to them),
    // and per cell of entryCells its root's spatial node, packed (nearest_node_lookup.h's fieldRootOfCell;
    // empty without entryCells or rootOfEntry: the kernels then look up the entry itself).
    const std::vector<gpu::GuideSpatialNode>& spatialNodes() const { return spatial_; }
    const std::vector<std::uint32_t>& rootGridWords() const { return rootGrid_.words; }
    const std::vector<gpu::GuideQuadNode>& quadNodes() const { return quads_; }
    std::size_t bytes() const;  // what the kernels read: nodes and root grid
    std::size_t maxBytes() const { return options_.maxBytes; }  // ... at most
    std::uint32_t passes() const { return passes_; }
    std::size_t leafCount() const { return leaves_.size(); }
    std::size_t sunPatchRootCount() const;  // roots whose portal is the sun's patch
    std::uint32_t rootCount() const { return std::uint32_t(roots_.size()); }
    std::uint32_t entryCount() const { return rootBase_ ? rootBase_ : rootCount(); }
    // The leaf holding p under entry (what guideFieldLeaf finds), as an index into spatialNodes().
    std::uint32_t leafAt(std::uint32_t entry, glm::vec3 p) const;

    // Everything learned so far, records of the pass under way included, as bytes; restore() on a field
    // built from the same roots and options makes it this field again, bit for bit (exact resume).
    std::string learnedState() const;
    // Throws std::runtime_error where the bytes are not a state of such a field (and stays as it was).
    void restore(const std::string& state);

private:
    struct Leaf {
        std::uint32_t node;  // its spatial node
        std::uint32_t root;
        glm::vec3 lo, hi;
        DirectionalQuadtree sampling, collecting;
        double records = 0.0;
        float guideProbability;
        float portalShare;
        // Per candidate c and q, this pass.
        std::array<std::array<double, kPortalShareCandidates.size()>, kGuideProbabilityCandidates.size()> secondMoment{};
        std::uint32_t depth = 0;      // splits between it and its root
        double outgoingSum = 0.0;     // of the records' L_o, this pass
        float outgoingRadiance = 0.0f;  // L_o as the kernels read it: the mean of the last pass with enough
        double directSum = 0.0;         // of the records' light samples, this pass
        float directRadiance = 0.0f;    // the part of L_o the light samples brought, from the same pass
        bool learned = false;           // `sampling` holds records (else the prior alone)
    };
    template <typename Archive, typename Field>
    static void transfer(Archive& a, Field& field);
    void learnProbability(Leaf& leaf) const;
    // The pass's records (`collecting`) added to what the leaf learned before, as the next `sampling`.
    void learnPassRecords(Leaf& leaf) const;
    // The portal shares q a leaf tries: all of kPortalShareCandidates where its root has a portal, else q = 0.
    std::size_t portalShareCount(const Leaf& leaf) const {
        return roots_[leaf.root].portal.share > 0.0f ? kPortalShareCandidates.size() : 1;
    }
    std::size_t worstCaseBytes(std::size_t leaves, std::size_t spatialNodes) const;
    void splitLeaf(std::size_t leaf);
    void splitWhileCrowded(std::size_t leaf, double records, double splitAt);
    void flatten();

    std::vector<FieldRoot> roots_;
    std::vector<PriorSplats> priorSplats_;  // per root: its prior as splatted
    std::uint32_t rootBase_ = 0;  // the spatial node of root 0: after the redirect entries, if any
    NearestNodeBricks rootGrid_;
    GuideFieldOptions options_;
    std::vector<gpu::GuideSpatialNode> spatial_;
    std::vector<std::uint32_t> leafOfNode_;  // per spatial node: its Leaf, or HOLLOW_INVALID_INDEX
    std::vector<Leaf> leaves_;
    std::vector<gpu::GuideQuadNode> quads_;
    std::uint32_t passes_ = 0;
    // add()'s counting sort, kept between calls so that a sample's buffers are not allocated afresh.
    struct SortScratch {
        std::vector<std::uint32_t> leafOfRecord, leafStart, recordOrder;
    } sortScratch_;
};

}  // namespace hollow
