#include "skeleton/thinning.h"

#include "skeleton/grid_neighbours.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

namespace hollow {
namespace {

constexpr std::uint8_t kObject = 1, kLocked = 2, kQueued = 4, kTouched = 8;

int parityOf(const GridShape& s, std::size_t i) {
    glm::ivec3 c = s.coords(i);
    return (c.x & 1) | ((c.y & 1) << 1) | ((c.z & 1) << 2);
}

class Thinning {
public:
    Thinning(const ByteGrid& voidCells, const std::vector<float>& d2, const SimplePointTable& table,
             const ThinningOptions& o, const std::vector<std::size_t>& anchors)
        : shape_(voidCells.shape), nb_(voidCells.shape), table_(table), options_(o) {
        state_.shape = shape_;
        state_.cells = voidCells.cells;  // kObject where void
        radius_.resize(d2.size());
        gate_.resize(d2.size());
        birth_.assign(d2.size(), 0);
        for (std::size_t i = 0; i < d2.size(); ++i) {
            radius_[i] = std::sqrt(d2[i]);
            gate_[i] = std::uint16_t(std::min(65000.0f, std::ceil(o.kappa * radius_[i])));
        }
        for (std::size_t a : anchors) {
            if (state_.cells[a] & kObject) state_.cells[a] |= kLocked;
        }
    }

    ThinningResult run() {
        seedBorder();
        std::vector<std::size_t> touched;
        int s = 0;
        std::size_t punctures = 0;
        for (;; ++s) {
            std::vector<std::size_t> candidates = gather(s, touched);
            if (candidates.empty() && s > maxGate_) {
                // Closed shells around cavities cannot thin to curves: open each one, then go on.
                touched = punctureCavities(punctures);
                if (touched.empty()) {
                    break;
                }
                continue;
            }
            std::vector<char> removable = snapshot(candidates, s);
            touched = deleteBySubfield(candidates, removable, s);
        }
        ThinningResult r;
        r.rounds = s;
        r.punctures = punctures;
        r.tests = tests_;
        r.skeleton.shape = shape_;
        r.skeleton.cells.resize(state_.cells.size());
        for (std::size_t i = 0; i < state_.cells.size(); ++i) {
            r.skeleton.cells[i] = state_.cells[i] & kObject;
            r.voxels += r.skeleton.cells[i];
        }
        return r;
    }

private:
    // Labels the background's 6-components; every one that does not reach the grid's border is a cavity
    // (design note section 3.4). In index order, deletes each skeleton voxel that touches a cavity and a
    // different background component, merging them (union-find, so a deletion never joins a component
    // with itself, which would open a tunnel). Returns the deleted voxels' neighbours to re-examine.
    std::vector<std::size_t> punctureCavities(std::size_t& punctures) {
        const std::uint32_t none = 0xffffffffu;
        std::vector<std::uint32_t> label(state_.cells.size(), none);
        std::vector<std::uint32_t> parent;
        std::vector<char> reachesBorder;
        std::vector<std::uint32_t> queue;
        for (std::size_t i = 0; i < state_.cells.size(); ++i) {
            if ((state_.cells[i] & kObject) || label[i] != none) continue;
            std::uint32_t id = std::uint32_t(parent.size());
            parent.push_back(id);
            reachesBorder.push_back(0);
            queue.assign(1, std::uint32_t(i));
            label[i] = id;
            for (std::size_t h = 0; h < queue.size(); ++h) {
                glm::ivec3 c = shape_.coords(queue[h]);
                reachesBorder[id] |= c.x == 0 || c.y == 0 || c.z == 0 || c.x == shape_.size.x - 1 ||
                                     c.y == shape_.size.y - 1 || c.z == shape_.size.z - 1;
                nb_.forEach6(queue[h], [&](std::size_t n) {
                    if (!(state_.cells[n] & kObject) && label[n] == none) {
                        label[n] = id;
                        queue.push_back(std::uint32_t(n));
                    }
                });
            }
        }
        auto find = [&](std::uint32_t x) {
            while (parent[x] != x) x = parent[x] = parent[parent[x]];
            return x;
        };
        std::vector<std::size_t> deleted;
        for (std::size_t i = 0; i < state_.cells.size(); ++i) {
            if (!(state_.cells[i] & kObject)) continue;
            std::array<std::uint32_t, 6> roots{};
            std::size_t count = 0;
            bool cavity = false;
            nb_.forEach6(i, [&](std::size_t n) {
                if (label[n] == none) return;
                std::uint32_t r = find(label[n]);
                if (std::find(roots.begin(), roots.begin() + std::ptrdiff_t(count), r) == roots.begin() + std::ptrdiff_t(count)) {
                    roots[count++] = r;
                    cavity |= !reachesBorder[r];
                }
            });
            if (count < 2 || !cavity) continue;
            for (std::size_t k = 1; k < count; ++k) {
                reachesBorder[roots[0]] |= reachesBorder[roots[k]];
                parent[roots[k]] = roots[0];
            }
            state_.cells[i] &= std::uint8_t(~kObject);
            label[i] = roots[0];
            deleted.push_back(i);
        }
        punctures += deleted.size();
        std::vector<std::size_t> touched;
        for (std::size_t i : deleted) {
            for (std::ptrdiff_t off : nb_.offsets26()) {
                std::size_t n = std::size_t(std::ptrdiff_t(i) + off);
                if ((state_.cells[n] & (kObject | kLocked | kTouched)) == kObject) {
                    state_.cells[n] |= kTouched;
                    touched.push_back(n);
                }
            }
        }
        return touched;
    }

    void queue(std::size_t i) {
        if (state_.cells[i] & kQueued) {
            return;
        }
        state_.cells[i] |= kQueued;
        if (buckets_.size() <= gate_[i]) {
            buckets_.resize(std::size_t(gate_[i]) + 1);
        }
        buckets_[gate_[i]].push_back(i);
        maxGate_ = std::max(maxGate_, int(gate_[i]));
    }

    // Void voxels with a solid face neighbour start the peeling, each at its gate.
    void seedBorder() {
        const std::ptrdiff_t faces[6] = {1, -1, shape_.size.x, -shape_.size.x,
                                         std::ptrdiff_t(shape_.size.x) * shape_.size.y,
                                         -std::ptrdiff_t(shape_.size.x) * shape_.size.y};
        for (std::size_t i = 0; i < state_.cells.size(); ++i) {
            if (!(state_.cells[i] & kObject)) {
                continue;
            }
            for (std::ptrdiff_t f : faces) {
                if (!(state_.cells[std::size_t(std::ptrdiff_t(i) + f)] & kObject)) {
                    queue(i);
                    break;
                }
            }
        }
    }

    // This round's candidates: the bucket of gate s plus the neighbours of last round's deletions (already
    // unique). Their order does not matter: every decision of a round reads only the state at its start or
    // voxels of other parities, so the result is the same for any order and thread count.
    std::vector<std::size_t> gather(int s, std::vector<std::size_t>& touched) {
        std::vector<std::size_t> c = std::move(touched);  // each carries the touched bit
        if (std::size_t(s) < buckets_.size()) {
            for (std::size_t i : buckets_[std::size_t(s)]) {
                state_.cells[i] &= std::uint8_t(~kQueued);
                if (!(state_.cells[i] & kTouched)) {
                    state_.cells[i] |= kTouched;
                    c.push_back(i);
                }
            }
            std::vector<std::size_t>().swap(buckets_[std::size_t(s)]);
        }
        std::vector<std::size_t> out;
        out.reserve(c.size());
        for (std::size_t i : c) {
            state_.cells[i] &= std::uint8_t(~kTouched);
            if ((state_.cells[i] & (kObject | kLocked)) == kObject) {
                out.push_back(i);
            }
        }
        return out;
    }

    std::uint32_t mask(std::size_t i) const {
        std::uint32_t m = 0;
        for (int b = 0; b < 26; ++b) {
            m |= std::uint32_t(state_.cells[std::size_t(std::ptrdiff_t(i) + nb_.offsets26()[std::size_t(b)])] & kObject) << b;
        }
        return m;
    }

    // Simplicity at the start of the round, curve births, and the lifetime lock.
    std::vector<char> snapshot(const std::vector<std::size_t>& c, int s) {
        std::vector<char> removable(c.size(), 0);
        tbb::parallel_for(std::size_t(0), c.size(), [&](std::size_t k) {
            std::size_t i = c[k];
            std::uint32_t m = mask(i);
            bool simple = table_.simple(m);
            if (table_.isthmus(m) && birth_[i] == 0) {
                birth_[i] = std::uint16_t(s + 1);
            }
            if (simple && birth_[i] != 0) {
                float lifetime = float(s + 1 - birth_[i]);
                if (lifetime >= std::max(float(options_.minLifetime), options_.beta * radius_[i])) {
                    state_.cells[i] |= kLocked;
                    simple = false;
                }
            }
            removable[k] = simple;
        });
        tests_ += c.size();
        return removable;
    }

    std::vector<std::size_t> deleteBySubfield(const std::vector<std::size_t>& c, const std::vector<char>& removable,
                                              int s) {
        std::array<std::vector<std::size_t>, 8> byParity;
        for (std::size_t k = 0; k < c.size(); ++k) {
            std::size_t i = c[k];
            if (removable[k] && gate_[i] <= s) {
                byParity[std::size_t(parityOf(shape_, i))].push_back(i);
            } else if (removable[k]) {
                queue(i);  // waits for its gate
            }
        }
        tbb::combinable<std::vector<std::size_t>> deleted;
        for (const std::vector<std::size_t>& subfield : byParity) {
            // No two voxels of one parity are 26-adjacent and each test reads only other parities, so the
            // deletions of one subfield are independent and equal some sequence of simple deletions.
            tbb::parallel_for(std::size_t(0), subfield.size(), [&](std::size_t k) {
                std::size_t i = subfield[k];
                if (table_.simple(mask(i))) {
                    state_.cells[i] &= std::uint8_t(~kObject);
                    deleted.local().push_back(i);
                }
            });
        }
        // Neighbours of deletions are next round's candidates, each once (the touched bit).
        tbb::combinable<std::vector<std::size_t>> touched;
        deleted.combine_each([&](const std::vector<std::size_t>& list) {
            tbb::parallel_for(std::size_t(0), list.size(), [&](std::size_t k) {
                for (std::ptrdiff_t off : nb_.offsets26()) {
                    std::size_t n = std::size_t(std::ptrdiff_t(list[k]) + off);
                    std::atomic_ref<std::uint8_t> cell(state_.cells[n]);
                    std::uint8_t before = cell.load(std::memory_order_relaxed);
                    if ((before & (kObject | kLocked | kTouched)) == kObject &&
                        !(cell.fetch_or(kTouched, std::memory_order_relaxed) & kTouched)) {
                        touched.local().push_back(n);
                    }
                }
            });
        });
        std::vector<std::size_t> out;
        touched.combine_each([&](const std::vector<std::size_t>& v) { out.insert(out.end(), v.begin(), v.end()); });
        return out;
    }

    GridShape shape_;
    GridNeighbours nb_;
    const SimplePointTable& table_;
    ThinningOptions options_;
    ByteGrid state_;
    std::vector<float> radius_;
    std::vector<std::uint16_t> gate_;
    std::vector<std::uint16_t> birth_;
    std::vector<std::vector<std::size_t>> buckets_;
    int maxGate_ = 0;
    std::size_t tests_ = 0;
};

}  // namespace

std::uint32_t neighbourhoodMask(const ByteGrid& grid, std::size_t i, std::uint8_t objectBit) {
    glm::ivec3 c = grid.shape.coords(i);
    std::uint32_t m = 0;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                glm::ivec3 n = c + glm::ivec3(dx, dy, dz);
                if ((dx || dy || dz) && grid.shape.contains(n) && (grid.at(n.x, n.y, n.z) & objectBit)) {
                    m |= 1u << neighbourBit(dx, dy, dz);
                }
            }
    return m;
}

ThinningResult thinToCurves(const ByteGrid& voidCells, const std::vector<float>& distance2,
                            const SimplePointTable& table, const ThinningOptions& options,
                            const std::vector<std::size_t>& anchors) {
    return Thinning(voidCells, distance2, table, options, anchors).run();
}

}  // namespace hollow
