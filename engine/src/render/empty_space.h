#pragma once
// Empty-space skipping for the direct path: the value range of every block of cells, built once
// per volume, and per render the blocks whose every value the TF leaves transparent. A sample
// in such a block contributes nothing (its opacity would be 0), so the ray steps over it without
// fetching: the image is the one without skipping, bit for bit.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tfs/core/parallel.h"
#include "tfs/tf/lut.h"

namespace tfs::render_detail {

struct CompositeTable;

/// Cells (the unit cubes between voxel centres) per block edge.
constexpr int kSkipBlock = 8;

/// Value range per block, over the voxels a trilinear sample in the block reads (its cells and
/// their far corners), so a sample's interpolated value always lies in its block's range.
struct BlockGrid {
    std::array<int, 3> cells{};   ///< cells per axis (voxels - 1)
    std::array<int, 3> blocks{};  ///< blocks per axis
    std::vector<std::array<float, 2>> range;

    [[nodiscard]] std::size_t index(int bx, int by, int bz) const {
        return (std::size_t(bz) * blocks[1] + by) * blocks[0] + bx;
    }
};

/// `values(i, j, k)` reads voxel (i, j, k) of a volume of `dims` voxels (each >= 2).
template <class Values>
BlockGrid makeBlockGrid(const std::array<int, 3>& dims, const Values& values);

/// One flag per block of `grid`: 1 where no value of the block's range falls in a value bin of
/// `domain` that `used` marks (one flag per value bin), whether the bin is taken as the floor
/// (direct path) or the nearest one (cache) of a sample's bin coordinate.
std::vector<std::uint8_t> blocksOutside(const BlockGrid& grid, const LutDomain& domain,
                                        const std::vector<std::uint8_t>& used);
/// For the direct path: the blocks `table` leaves transparent in every gradient bin.
std::vector<std::uint8_t> transparentBlocks(const BlockGrid& grid, const CompositeTable& table);
/// For the cache: the blocks whose every value falls outside `support` (one flag per cell).
std::vector<std::uint8_t> unsupportedBlocks(const BlockGrid& grid, const LutDomain& domain,
                                            const std::vector<std::uint8_t>& support);

/// Where samples can be seen at all: positions (voxel-index coordinates) in [lo, hi) per axis,
/// the box around every block a render does not skip; outside it every block is skipped.
struct VisibleBox {
    std::array<float, 3> lo{}, hi{};
    bool empty = true;
};
VisibleBox visibleBox(const BlockGrid& grid, const std::vector<std::uint8_t>& skipped);
/// Narrows the samples [first, last) of a ray (sample k at start + k * step) to those that may
/// lie in `box`, with a sample of margin each side for rounding.
void clipToBox(const VisibleBox& box, const std::array<float, 3>& start,
               const std::array<float, 3>& step, int& first, int& last);

/// The block of the cell fetch() reads for position p (voxel-index coordinates); `cell` gets
/// that cell.
inline std::size_t blockAt(const BlockGrid& grid, const std::array<float, 3>& p,
                           std::array<int, 3>& cell) {
    for (int q = 0; q < 3; ++q) {
        const int c = static_cast<int>(p[q]);
        cell[q] = c < 0 ? 0 : (c > grid.cells[q] - 1 ? grid.cells[q] - 1 : c);
    }
    return grid.index(cell[0] / kSkipBlock, cell[1] / kSkipBlock, cell[2] / kSkipBlock);
}

/// Cells per block edge as a power of two (kSkipBlock = 1 << kSkipShift): a ray looks up its
/// block at every block it crosses, where shifts cost far less than divisions.
constexpr int kSkipShift = 3;
static_assert(kSkipBlock == 1 << kSkipShift);

/// Skip flags of one render over blocks of 2^`shift` cells (a multiple of kSkipBlock): the
/// fine level is the block grid's, a coarse one crosses empty space in fewer, longer jumps.
struct SkipLevel {
    int shift = kSkipShift;
    std::array<int, 3> blocks{};
    std::vector<std::uint8_t> skipped;

    /// The block of a cell (cells are never negative).
    [[nodiscard]] std::size_t index(const std::array<int, 3>& cell) const {
        return (std::size_t(cell[2] >> shift) * blocks[1] + (cell[1] >> shift)) * blocks[0] +
               (cell[0] >> shift);
    }
};
/// The fine level from per-block flags of `grid`.
SkipLevel fineLevel(const BlockGrid& grid, std::vector<std::uint8_t> skipped);
/// Blocks of 2^`factorShift` fine blocks along each axis, skipped where all of theirs are.
SkipLevel coarseLevel(const SkipLevel& fine, int factorShift);

/// The cell fetch() reads for position p (voxel-index coordinates).
inline std::array<int, 3> cellAt(const BlockGrid& grid, const std::array<float, 3>& p) {
    std::array<int, 3> cell;
    for (int q = 0; q < 3; ++q) {
        const int c = static_cast<int>(p[q]);
        cell[q] = c < 0 ? 0 : (c > grid.cells[q] - 1 ? grid.cells[q] - 1 : c);
    }
    return cell;
}

/// Steps a ray can surely take from `p` (voxel-index coordinates, in the cell `cell`) without
/// leaving that cell's block of `level`; 0 when unsure. `inverseStep` holds 1 / step per axis
/// (0 where the ray does not move along it). Inline: called once per block a ray crosses.
inline int stepsInsideBlock(const SkipLevel& level, const std::array<float, 3>& p,
                            const std::array<float, 3>& inverseStep,
                            const std::array<int, 3>& cell) {
    float steps = 1e9f;
    for (int q = 0; q < 3; ++q) {
        const int b = cell[q] >> level.shift;
        if (inverseStep[q] > 0.0f) {
            // The last block also holds the positions clamped into its last cell.
            if (b + 1 < level.blocks[q])
                steps = std::min(steps, (float((b + 1) << level.shift) - p[q]) * inverseStep[q]);
        } else if (inverseStep[q] < 0.0f) {
            // Positions below 0 are clamped into block 0.
            if (b > 0) steps = std::min(steps, (float(b << level.shift) - p[q]) * inverseStep[q]);
        }
    }
    // Position p + n * step stays inside while n < steps. A hundredth of a step of margin
    // covers the rounding of p and of this estimate (both far below it).
    const float n = std::ceil(steps - 0.01f) - 1.0f;
    return n > 0.0f ? (n < 1e8f ? static_cast<int>(n) : 100000000) : 0;
}
/// 1 / step per axis, 0 where the step is 0.
inline std::array<float, 3> inverseSteps(const std::array<float, 3>& step) {
    return {step[0] != 0.0f ? 1.0f / step[0] : 0.0f, step[1] != 0.0f ? 1.0f / step[1] : 0.0f,
            step[2] != 0.0f ? 1.0f / step[2] : 0.0f};
}

template <class Values>
BlockGrid makeBlockGrid(const std::array<int, 3>& dims, const Values& values) {
    BlockGrid g;
    for (int q = 0; q < 3; ++q) {
        g.cells[q] = dims[q] - 1;
        g.blocks[q] = (g.cells[q] + kSkipBlock - 1) / kSkipBlock;
    }
    g.range.assign(std::size_t(g.blocks[0]) * g.blocks[1] * g.blocks[2], {0.0f, 0.0f});
    // Slabs of blocks in parallel: each writes its own ranges.
    parallelFor(g.blocks[2], 0, [&](int bz) {
        for (int by = 0; by < g.blocks[1]; ++by)
            for (int bx = 0; bx < g.blocks[0]; ++bx) {
                float lo = values(bx * kSkipBlock, by * kSkipBlock, bz * kSkipBlock), hi = lo;
                // Cells [b * B, (b + 1) * B) read voxels up to (b + 1) * B inclusive.
                const int i1 = std::min(dims[0] - 1, (bx + 1) * kSkipBlock);
                const int j1 = std::min(dims[1] - 1, (by + 1) * kSkipBlock);
                const int k1 = std::min(dims[2] - 1, (bz + 1) * kSkipBlock);
                for (int k = bz * kSkipBlock; k <= k1; ++k)
                    for (int j = by * kSkipBlock; j <= j1; ++j)
                        for (int i = bx * kSkipBlock; i <= i1; ++i) {
                            const float v = values(i, j, k);
                            lo = v < lo ? v : lo;
                            hi = v > hi ? v : hi;
                        }
                g.range[g.index(bx, by, bz)] = {lo, hi};
            }
    });
    return g;
}

}  // namespace tfs::render_detail
