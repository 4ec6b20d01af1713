#include "guide/guide_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "scene/byte_archive.h"
#include "shared/equal_area.h"

namespace hollow {

namespace {

// A portal's density (guide_portal.h) finds a point's place on it by projecting onto its edges, which
// holds only where they are at right angles: a parallelogram would be drawn by one density and weighed
// by another.
bool portalIsRectangle(const gpu::GuidePortal& p) {
    const float lengths = glm::length(p.edgeU) * glm::length(p.edgeV);
    return !(lengths > 0.0f) || std::abs(glm::dot(p.edgeU, p.edgeV)) <= 1e-4f * lengths;
}

}  // namespace

GuideField::GuideField(FieldRoots roots, const GuideFieldOptions& options)
    : roots_(std::move(roots.roots)), rootBase_(std::uint32_t(roots.rootOfEntry.size())), options_(options) {
    if (roots_.empty()) throw std::invalid_argument("a guide field needs at least one spatial root");
    for (const FieldRoot& root : roots_) {
        if (!portalIsRectangle(root.portal)) throw std::invalid_argument("a guide field portal's edges must be at right angles");
    }
    for (std::uint32_t root : roots.rootOfEntry) {
        if (root >= roots_.size()) throw std::invalid_argument("a guide field entry leads to no root");
        spatial_.push_back({HOLLOW_GUIDE_SPATIAL_REDIRECT, 0.0f, rootBase_ + root, 0.0f, 0.0f, 0.0f, {}});
        leafOfNode_.push_back(HOLLOW_INVALID_INDEX);
    }
    for (std::uint32_t r = 0; r < roots_.size(); ++r) {
        priorSplats_.push_back(priorSplats(roots_[r].prior));
        const float c = roots_[r].prior.guideProbability;
        spatial_.push_back({HOLLOW_GUIDE_SPATIAL_LEAF, 0.0f, 0u, c, 0.0f, 0.0f, {}});
        leafOfNode_.push_back(r);
        Leaf leaf{rootBase_ + r, r, roots_[r].lo, roots_[r].hi, {}, {}, 0.0, c,
                  roots_[r].portal.share};
        leaf.sampling = priorTree(priorSplats_[r], options_.quadSplitFraction, options_.maxQuadDepth,
                                  options_.maxQuadNodes);
        leaf.collecting = leaf.sampling.refined(options_.quadSplitFraction, options_.maxQuadDepth, options_.maxQuadNodes);
        leaves_.push_back(std::move(leaf));
    }
    if (roots.entryCells && rootBase_ > 0) {
        std::vector<std::uint32_t> rootNodeOfEntry = roots.rootOfEntry;
        for (std::uint32_t& node : rootNodeOfEntry) node += rootBase_;
        rootGrid_ = packNearestNodeGrid(*roots.entryCells, rootNodeOfEntry);
    }
    flatten();
}

std::uint32_t GuideField::leafAt(std::uint32_t entry, glm::vec3 p) const {
    std::uint32_t i = entry;
    while (spatial_[i].axis != HOLLOW_GUIDE_SPATIAL_LEAF) {
        const gpu::GuideSpatialNode& s = spatial_[i];
        i = s.axis == HOLLOW_GUIDE_SPATIAL_REDIRECT ? s.child : s.child + (p[int(s.axis)] >= s.split ? 1u : 0u);
    }
    return i;
}

std::size_t GuideField::sunPatchRootCount() const {
    return std::size_t(std::count_if(roots_.begin(), roots_.end(), [](const FieldRoot& r) { return r.portalIsSunPatch; }));
}

// Records go to their leaves in parallel, each leaf's in their given order: the sums, and so the field,
// do not depend on the thread count. A record names the leaf its vertex found in this pass's field.
void GuideField::add(const gpu::GuideFieldRecord* records, std::size_t count, double weight) {
    if (count >= HOLLOW_INVALID_INDEX) throw std::invalid_argument("too many guide field records in one call");
    // Counting sort by leaf, stable, in buffers kept between calls (a sample's records at a time).
    std::vector<std::uint32_t>& leafOf = sortScratch_.leafOfRecord;
    std::vector<std::uint32_t>& start = sortScratch_.leafStart;
    std::vector<std::uint32_t>& order = sortScratch_.recordOrder;
    leafOf.assign(count, HOLLOW_INVALID_INDEX);
    start.assign(leaves_.size() + 1, 0u);
    for (std::size_t k = 0; k < count; ++k) {
        const gpu::GuideFieldRecord& r = records[k];
        if (r.leaf < leafOfNode_.size() && r.mixturePdf > 0.0f && std::isfinite(r.radiance / r.mixturePdf)) {
            leafOf[k] = leafOfNode_[r.leaf];  // HOLLOW_INVALID_INDEX for a node that is not a leaf
            if (leafOf[k] != HOLLOW_INVALID_INDEX) ++start[leafOf[k] + 1];
        }
    }
    for (std::size_t l = 0; l < leaves_.size(); ++l) start[l + 1] += start[l];
    order.resize(start.back());
    for (std::size_t k = 0; k < count; ++k) {
        if (leafOf[k] != HOLLOW_INVALID_INDEX) order[start[leafOf[k]]++] = std::uint32_t(k);
    }
    // Each leaf's next slot is now where the following leaf starts. A leaf's records lie scattered over
    // the sample's (megabytes of them): each is fetched a few records ahead, else the wait for it is
    // most of the learning (door-ajar, CPU).
    constexpr std::uint32_t kPrefetchAhead = 8;
    tbb::parallel_for(std::size_t(0), leaves_.size(), [&](std::size_t l) {
        Leaf& leaf = leaves_[l];
        for (std::uint32_t j = l == 0 ? 0u : start[l - 1]; j < start[l]; ++j) {
            if (j + kPrefetchAhead < start[l]) __builtin_prefetch(&records[order[j + kPrefetchAhead]]);
            const gpu::GuideFieldRecord& r = records[order[j]];
            leaf.records += weight;
            const bool finite = std::isfinite(r.outgoing) && std::isfinite(r.direct);
            leaf.outgoingSum += finite ? weight * double(r.outgoing) : 0.0;
            leaf.directSum += finite ? weight * double(r.direct) : 0.0;
            if (!options_.directional) continue;
            leaf.collecting.splat(gpu::directionToSquare(r.direction), float(weight) * (r.radiance / r.mixturePdf));
            // E[(f L)^2 / (p_drawn p_cq)] over the drawn directions is the second moment under (c, q).
            const double estimate = double(r.bsdfCosine) * double(r.radiance);
            const std::size_t shares = portalShareCount(leaf);
            for (std::size_t c = 0; c < kGuideProbabilityCandidates.size(); ++c) {
                const double pc = kGuideProbabilityCandidates[c];
                // At c = 0 the guide is not drawn, so q does not matter: learnProbability reads q = 0 alone.
                for (std::size_t q = 0; q < (c == 0 ? 1 : shares); ++q) {
                    const double pq = kPortalShareCandidates[q];
                    const double guide = (1.0 - pq) * r.guidePdf + pq * r.portalPdf;
                    const double mixture = pc * guide + (1.0 - pc) * r.bsdfPdf;
                    leaf.secondMoment[c][q] += mixture > 0.0 ? weight * estimate * estimate / (double(r.mixturePdf) * mixture) : 0.0;
                }
            }
        }
    });
}

// The candidates c and q of least second moment, once the leaf has records enough to tell. A leaf
// without a portal tries q = 0 alone; one that turns off (c = 0) keeps its q for the vertices that
// explore.
void GuideField::learnProbability(Leaf& leaf) const {
    if (leaf.records < options_.minRecordsForProbability) return;
    const std::size_t shares = portalShareCount(leaf);
    std::size_t bestC = 0, bestQ = 0;
    for (std::size_t c = 1; c < kGuideProbabilityCandidates.size(); ++c) {
        for (std::size_t q = 0; q < shares; ++q) {
            if (leaf.secondMoment[c][q] < leaf.secondMoment[bestC][bestQ]) {
                bestC = c;
                bestQ = q;
            }
        }
    }
    leaf.guideProbability = kGuideProbabilityCandidates[bestC];
    if (bestC > 0 && shares > 1) leaf.portalShare = kPortalShareCandidates[bestQ];
}

// The leaf becomes two across the longest side of its box; both start from its distributions.
void GuideField::splitLeaf(std::size_t index) {
    Leaf first = leaves_[index];
    glm::vec3 extent = first.hi - first.lo;
    std::uint32_t axis = extent.x >= extent.y && extent.x >= extent.z ? 0u : (extent.y >= extent.z ? 1u : 2u);
    float split = 0.5f * (first.lo[int(axis)] + first.hi[int(axis)]);
    std::uint32_t child = std::uint32_t(spatial_.size());
    spatial_[first.node] = {axis, split, child, 0.0f, 0.0f, 0.0f, {}};
    first.secondMoment = {};
    leafOfNode_[first.node] = HOLLOW_INVALID_INDEX;
    first.depth += 1;
    // Each half holds half of what the leaf learned, so that its own next records weigh as much.
    first.sampling.scale(0.5f);
    Leaf second = first;
    first.node = child;
    first.hi[int(axis)] = split;
    second.node = child + 1;
    second.lo[int(axis)] = split;
    second.secondMoment = {};
    for (int i = 0; i < 2; ++i) {
        spatial_.push_back(
            {HOLLOW_GUIDE_SPATIAL_LEAF, 0.0f, 0u, first.guideProbability, first.outgoingRadiance, first.directRadiance, {}});
    }
    leafOfNode_.push_back(std::uint32_t(index));
    leafOfNode_.push_back(std::uint32_t(leaves_.size()));
    leaves_[index] = std::move(first);
    leaves_.push_back(std::move(second));
}

// PPG's rule: a leaf of more than splitAt records splits, and its halves, each assumed to hold half the
// records, split again while they hold more, as far as the memory bound and the depth bound allow.
void GuideField::splitWhileCrowded(std::size_t index, double records, double splitAt) {
    if (records <= splitAt || leaves_[index].depth >= kMaxSpatialDepth ||
        worstCaseBytes(leaves_.size() + 1, spatial_.size() + 2) > options_.maxBytes) {
        return;
    }
    const std::size_t second = leaves_.size();
    splitLeaf(index);
    splitWhileCrowded(index, 0.5 * records, splitAt);
    splitWhileCrowded(second, 0.5 * records, splitAt);
}

void GuideField::learnPassRecords(Leaf& leaf) const {
    const float flux = leaf.collecting.totalFlux();
    if (!(flux > 0.0f) || !(leaf.records > 0.0)) return;  // the distribution stays what it was
    if (leaf.learned) {
        leaf.collecting.addFluxOf(leaf.sampling);  // the earlier passes, their prior share within
    } else {
        // The prior keeps the share K / (K + n) of the flux; it fades as later passes add theirs.
        splatPrior(leaf.collecting, priorSplats_[leaf.root], flux * options_.priorCount / float(leaf.records));
    }
    leaf.sampling = std::move(leaf.collecting);
    leaf.learned = true;
}

void GuideField::endPass() {
    const double splitAt = options_.spatialSplitRecords * std::sqrt(std::pow(2.0, double(passes_)));
    const std::size_t leafCount = leaves_.size();
    for (std::size_t i = 0; i < leafCount; ++i) {
        Leaf& leaf = leaves_[i];
        learnPassRecords(leaf);
        leaf.collecting = leaf.sampling.refined(options_.quadSplitFraction, options_.maxQuadDepth, options_.maxQuadNodes);
        learnProbability(leaf);
        if (leaf.records >= options_.minRecordsForOutgoing) {
            leaf.outgoingRadiance = float(leaf.outgoingSum / leaf.records);
            leaf.directRadiance = float(leaf.directSum / leaf.records);
        }
        leaf.outgoingSum = 0.0;
        leaf.directSum = 0.0;
        leaf.secondMoment = {};
        const double records = leaf.records;
        leaf.records = 0.0;
        splitWhileCrowded(i, records, splitAt);
    }
    ++passes_;
    flatten();
}

void GuideField::flatten() {
    quads_.clear();
    for (const Leaf& leaf : leaves_) {
        spatial_[leaf.node].child = leaf.sampling.appendTo(quads_);
        spatial_[leaf.node].guideProbability = leaf.guideProbability;
        spatial_[leaf.node].outgoingRadiance = leaf.outgoingRadiance;
        spatial_[leaf.node].directRadiance = leaf.directRadiance;
        spatial_[leaf.node].portal = roots_[leaf.root].portal;
        spatial_[leaf.node].portal.share = leaf.portalShare;
    }
}

// Every leaf's quadtree may grow to maxQuadNodes in later passes without a split: a split is allowed
// only while the field stays within maxBytes even then.
std::size_t GuideField::worstCaseBytes(std::size_t leaves, std::size_t spatialNodes) const {
    return leaves * options_.maxQuadNodes * sizeof(gpu::GuideQuadNode) + spatialNodes * sizeof(gpu::GuideSpatialNode) +
           rootGrid_.bytes();
}

namespace {

template <typename Archive, typename Tree>
void transferTree(Archive& a, Tree& tree) {
    if constexpr (Archive::reading) {
        std::vector<gpu::GuideQuadNode> nodes;
        a.field(nodes);
        tree = DirectionalQuadtree::fromNodes(std::move(nodes));
    } else {
        a.field(tree.nodes());
    }
}

}  // namespace

// The learned state's format: the pass count, the spatial nodes, and every leaf's fields and two
// quadtrees (the kernels' quadtree nodes follow from them). Field is GuideField or const GuideField.
template <typename Archive, typename Field>
void GuideField::transfer(Archive& a, Field& f) {
    std::uint32_t roots = std::uint32_t(f.roots_.size()), base = f.rootBase_;
    a.field(roots);
    a.field(base);
    if (roots != f.roots_.size() || base != f.rootBase_) throw std::runtime_error("a field of other roots");
    a.field(f.passes_);
    a.field(f.spatial_);
    a.field(f.leafOfNode_);
    const std::size_t leaves = a.count(f.leaves_.size(), f.spatial_.size());
    if constexpr (Archive::reading) f.leaves_.resize(leaves);
    for (auto& l : f.leaves_) {
        a.field(l.node);
        a.field(l.root);
        a.field(l.lo);
        a.field(l.hi);
        a.field(l.records);
        a.field(l.guideProbability);
        a.field(l.portalShare);
        a.field(l.secondMoment);
        a.field(l.depth);
        a.field(l.outgoingSum);
        a.field(l.outgoingRadiance);
        a.field(l.directSum);
        a.field(l.directRadiance);
        a.field(l.learned);
        transferTree(a, l.sampling);
        transferTree(a, l.collecting);
    }
}

std::string GuideField::learnedState() const {
    return archived(*this, [](ArchiveWriter& w, const GuideField& f) { transfer(w, f); });
}

void GuideField::restore(const std::string& state) {
    GuideField restored = unarchived(*this, state, [](ArchiveReader& r, GuideField& f) { transfer(r, f); });
    if (restored.leafOfNode_.size() != restored.spatial_.size()) throw std::runtime_error("inconsistent spatial tree");
    for (const Leaf& l : restored.leaves_) {
        if (l.node >= restored.spatial_.size() || l.root >= roots_.size()) throw std::runtime_error("a leaf out of range");
    }
    *this = std::move(restored);
    flatten();
}

std::size_t GuideField::bytes() const {
    return spatial_.size() * sizeof(gpu::GuideSpatialNode) + quads_.size() * sizeof(gpu::GuideQuadNode) +
           rootGrid_.bytes();
}

}  // namespace hollow
