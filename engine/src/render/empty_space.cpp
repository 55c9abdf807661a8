#include "empty_space.h"

#include <algorithm>
#include <cmath>

#include "render_internal.h"

namespace tfs::render_detail {

std::vector<std::uint8_t> blocksOutside(const BlockGrid& grid, const LutDomain& dom,
                                        const std::vector<std::uint8_t>& used) {
    std::vector<int> usedUpTo(std::size_t(dom.valueBins) + 1, 0);  // used bins below b
    for (int b = 0; b < dom.valueBins; ++b) usedUpTo[b + 1] = usedUpTo[b] + (used[b] ? 1 : 0);
    std::vector<std::uint8_t> out(grid.range.size());
    for (std::size_t i = 0; i < grid.range.size(); ++i) {
        // A value v is classified by floor(bin(v)) and the bin after it (direct path) or by the
        // nearest bin (cache), both inside [floor, floor + 1]; one more bin each side because an
        // interpolated value can leave the range by a rounding error.
        const int b0 = std::max(0, static_cast<int>(dom.valueToBin(grid.range[i][0])) - 1);
        const int b1 =
            std::min(dom.valueBins - 1, static_cast<int>(dom.valueToBin(grid.range[i][1])) + 2);
        out[i] = usedUpTo[b1 + 1] == usedUpTo[b0] ? 1 : 0;
    }
    return out;
}

std::vector<std::uint8_t> transparentBlocks(const BlockGrid& grid, const CompositeTable& table) {
    const LutDomain& dom = table.domain;
    std::vector<std::uint8_t> opaque(dom.valueBins, 0);
    for (int g = 0; g < dom.gradientBins; ++g)
        for (int b = 0; b < dom.valueBins; ++b)
            if (table.entries[std::size_t(g) * dom.valueBins + b][3] > 0.0f) opaque[b] = 1;
    return blocksOutside(grid, dom, opaque);
}

std::vector<std::uint8_t> unsupportedBlocks(const BlockGrid& grid, const LutDomain& dom,
                                            const std::vector<std::uint8_t>& support) {
    std::vector<std::uint8_t> used(dom.valueBins, 0);
    for (int g = 0; g < dom.gradientBins; ++g)
        for (int b = 0; b < dom.valueBins; ++b)
            if (support[std::size_t(g) * dom.valueBins + b]) used[b] = 1;
    return blocksOutside(grid, dom, used);
}

SkipLevel fineLevel(const BlockGrid& grid, std::vector<std::uint8_t> skipped) {
    SkipLevel level;
    level.shift = kSkipShift;
    level.blocks = grid.blocks;
    level.skipped = std::move(skipped);
    return level;
}

SkipLevel coarseLevel(const SkipLevel& fine, int factorShift) {
    SkipLevel c;
    c.shift = fine.shift + factorShift;
    const int factor = 1 << factorShift;
    for (int q = 0; q < 3; ++q) c.blocks[q] = (fine.blocks[q] + factor - 1) / factor;
    c.skipped.assign(std::size_t(c.blocks[0]) * c.blocks[1] * c.blocks[2], 1);
    for (int bz = 0; bz < fine.blocks[2]; ++bz)
        for (int by = 0; by < fine.blocks[1]; ++by)
            for (int bx = 0; bx < fine.blocks[0]; ++bx)
                if (!fine.skipped[(std::size_t(bz) * fine.blocks[1] + by) * fine.blocks[0] + bx])
                    c.skipped[(std::size_t(bz / factor) * c.blocks[1] + by / factor) * c.blocks[0] +
                              bx / factor] = 0;
    return c;
}

VisibleBox visibleBox(const BlockGrid& grid, const std::vector<std::uint8_t>& skipped) {
    std::array<int, 3> lo{grid.blocks}, hi{-1, -1, -1};
    for (int bz = 0; bz < grid.blocks[2]; ++bz)
        for (int by = 0; by < grid.blocks[1]; ++by)
            for (int bx = 0; bx < grid.blocks[0]; ++bx) {
                if (skipped[grid.index(bx, by, bz)]) continue;
                const int b[3] = {bx, by, bz};
                for (int q = 0; q < 3; ++q) {
                    lo[q] = std::min(lo[q], b[q]);
                    hi[q] = std::max(hi[q], b[q]);
                }
            }
    VisibleBox box;
    if (hi[0] < 0) return box;
    box.empty = false;
    for (int q = 0; q < 3; ++q) {
        // Positions below 0 are clamped into the first block, those past the last cell into
        // the last one.
        box.lo[q] = lo[q] == 0 ? -1e30f : float(lo[q] * kSkipBlock);
        box.hi[q] = hi[q] == grid.blocks[q] - 1 ? 1e30f : float((hi[q] + 1) * kSkipBlock);
    }
    return box;
}

void clipToBox(const VisibleBox& box, const std::array<float, 3>& start,
               const std::array<float, 3>& step, int& first, int& last) {
    if (box.empty) {
        last = first;
        return;
    }
    double k0 = first, k1 = last;
    for (int q = 0; q < 3; ++q) {
        if (step[q] == 0.0f) {
            if (start[q] < box.lo[q] - 1e-3f || start[q] > box.hi[q] + 1e-3f) k1 = k0;
            continue;
        }
        double a = (double(box.lo[q]) - start[q]) / step[q];
        double b = (double(box.hi[q]) - start[q]) / step[q];
        if (a > b) std::swap(a, b);
        k0 = std::max(k0, std::floor(a) - 1.0);
        k1 = std::min(k1, std::ceil(b) + 1.0);
    }
    if (k1 <= k0) {
        last = first;
        return;
    }
    first = static_cast<int>(k0);
    last = static_cast<int>(k1);
}

}  // namespace tfs::render_detail
