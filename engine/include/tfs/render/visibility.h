#pragma once
// Which classification cells make what a viewer sees: used to carry a feature selected on one
// view into another (paper 4.6: selected features are re-rendered from the common camera).
#include <vector>

#include "tfs/core/image.h"
#include "tfs/render/renderer.h"

namespace tfs {

/// For every cell of lut.domain, the share of the composited opacity it contributes to the
/// pixels the mask selects (all pixels when mask is null), summed over those pixels: sample
/// weight (1 - accumulated alpha) * alpha, as in front-to-back compositing.
/// Throws InputError on a bad camera or size, or a mask whose size differs from the settings'.
std::vector<double> visibleContribution(const PreparedVolume& volume, const Lut& lut,
                                        const Camera& camera, const RenderSettings& settings,
                                        const Mask* mask);

/// The LUT restricted to the feature: cells (widened by `spread` value bins either side) whose
/// contribution is at least `share` of the largest cell's keep their opacity, others become
/// transparent.
Lut restrictToVisible(const Lut& lut, const std::vector<double>& contribution, double share = 0.02,
                      int spread = 8);

}  // namespace tfs
