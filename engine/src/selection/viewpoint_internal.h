#pragma once
// The coarse opacity grid the viewpoint search sweeps (private to the selection module).
#include <array>
#include <vector>

#include "tfs/render/clipping.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/lut.h"

namespace tfs::selection_detail {

struct OpacityGrid {
    std::array<int, 3> dims{0, 0, 0};
    std::array<double, 3> spacing{1, 1, 1};  ///< mm per coarse voxel
    std::vector<float> extinction;           ///< mean of -ln(1 - alpha) / unit over the block, 1/mm
    std::vector<float> importance;           ///< mean of alpha over the block
    std::array<double, 3> origin{0, 0, 0};   ///< world position of coarse voxel (0,0,0)'s centre

    [[nodiscard]] std::size_t index(int i, int j, int k) const {
        return (std::size_t(k) * dims[1] + j) * dims[0] + i;
    }
};

/// Classifies every voxel through the LUT and averages into blocks so that the longest axis has
/// about `gridSize` voxels. `unit` is the distance the LUT's opacities are given for (mm).
/// Voxels `clipping` cuts away count as transparent.
OpacityGrid buildOpacityGrid(const PreparedVolume& volume, const Lut& lut, double unit,
                             int gridSize, int threads, const Clipping& clipping);

/// Transmittance from a camera looking along `direction` (unit) to each important coarse voxel's
/// centre (1 for the others).
std::vector<float> transmittance(const OpacityGrid& grid, const std::array<double, 3>& direction);

/// Normalised entropy of w_j T_j over the voxels with w_j > 0 (1 when fewer than two).
double viewEntropy(const OpacityGrid& grid, const std::vector<float>& transmittance);

}  // namespace tfs::selection_detail
