#pragma once
// The counts behind a 2D TF editor: voxels binned by data value x gradient magnitude, with the
// renderer's own gradients, so the histogram lines up with what the 2D widgets classify.
#include <cstddef>
#include <vector>

#include "tfs/render/renderer.h"

namespace tfs {

struct ValueGradientHistogram {
    int valueBins = 0, gradientBins = 0;
    std::vector<std::size_t> counts;  ///< gradientBins rows of valueBins, row 0 = gradient 0
    [[nodiscard]] std::size_t at(int valueBin, int gradientBin) const {
        return counts[static_cast<std::size_t>(gradientBin) * valueBins + valueBin];
    }
};

/// Bins every voxel over [valueMin, valueMax] x [0, gradientMax] (both top bins closed); voxels
/// outside either range are left out. Throws nothing; bins < 1 give an empty histogram.
ValueGradientHistogram valueGradientHistogram(const PreparedVolume& volume, double valueMin,
                                              double valueMax, double gradientMax, int valueBins,
                                              int gradientBins);

}  // namespace tfs
