#pragma once
// Empty-space skipping for the direct path: the value range of every block of cells, built once
// per volume, and per render the blocks whose every value the TF leaves transparent. A sample
// in such a block contributes nothing (its opacity would be 0), so the ray steps over it without
// fetching: the image is the one without skipping, bit for bit.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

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

/// Steps a ray can surely take from `p` (voxel-index coordinates, in the cell `cell`) without
/// leaving that cell's block, one step of margin for rounding; 0 when unsure.
int stepsInsideBlock(const BlockGrid& grid, const std::array<float, 3>& p,
                     const std::array<float, 3>& step, const std::array<int, 3>& cell);

template <class Values>
BlockGrid makeBlockGrid(const std::array<int, 3>& dims, const Values& values) {
    BlockGrid g;
    for (int q = 0; q < 3; ++q) {
        g.cells[q] = dims[q] - 1;
        g.blocks[q] = (g.cells[q] + kSkipBlock - 1) / kSkipBlock;
    }
    g.range.assign(std::size_t(g.blocks[0]) * g.blocks[1] * g.blocks[2], {0.0f, 0.0f});
    for (int bz = 0; bz < g.blocks[2]; ++bz)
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
    return g;
}

}  // namespace tfs::render_detail
