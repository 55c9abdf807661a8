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

int stepsInsideBlock(const BlockGrid& grid, const std::array<float, 3>& p,
                     const std::array<float, 3>& step, const std::array<int, 3>& cell) {
    float steps = 1e9f;
    for (int q = 0; q < 3; ++q) {
        const int b = cell[q] / kSkipBlock;
        if (step[q] > 0.0f) {
            // The last block also holds the positions clamped into its last cell.
            if (b + 1 >= grid.blocks[q]) continue;
            steps = std::min(steps, (float((b + 1) * kSkipBlock) - p[q]) / step[q]);
        } else if (step[q] < 0.0f) {
            if (b == 0) continue;  // positions below 0 are clamped into block 0
            steps = std::min(steps, (float(b * kSkipBlock) - p[q]) / step[q]);
        }
    }
    // Position p + n * step stays inside while n < steps; one step of margin for rounding.
    const float n = std::floor(steps) - 1.0f;
    return n > 0.0f ? (n < 1e8f ? static_cast<int>(n) : 100000000) : 0;
}

}  // namespace tfs::render_detail
