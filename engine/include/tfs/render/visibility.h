#pragma once
// What reaches the screen, in object space (after Correa & Ma's visibility histograms): which
// classification cells make what a viewer sees, used to carry a feature selected on one view into
// another (paper 4.6), and how much of the composited opacity each source TF of an edit
// contributes, used by the edit energy's visibility term and reported as visibility shares.
#include <cstddef>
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

/// How each cell's composited opacity is split among an edit's source TFs: in proportion to
/// their opacities there (a cell one source alone classifies is all its own, a cell no source
/// classifies belongs to none).
struct VisibilityAttribution {
    int sources = 0;
    std::vector<float> shares;  ///< cell * sources + k

    [[nodiscard]] bool empty() const { return sources == 0; }
};

/// Throws Error when there are no LUTs or they lie on different domains.
VisibilityAttribution makeAttribution(const std::vector<Lut>& sourceLuts);

/// Per pixel, what each source's samples put on screen: the sum over the pixel's composited
/// samples of (1 - accumulated opacity) * opacity * the source's attribution, and in the last
/// column what no source classifies. The columns of a pixel sum to its composited opacity.
struct VisibleWeights {
    int width = 0, height = 0, sources = 0;
    /// Pixels measured: those with x and y multiples of step (the others hold 0). The direct
    /// path measures every pixel; the cached path every second one from 128 x 128 up.
    int step = 1;
    std::vector<float> values;  ///< (y * width + x) * (sources + 1) + k

    /// Sum of column k (sources = the unattributed column) over the mask's pixels (all when
    /// null). Throws Error for a k out of range or a mask of another size.
    [[nodiscard]] double sum(int k, const Mask* mask = nullptr) const;
    /// Per source, its share of the composited opacity inside the mask (0 where nothing is
    /// visible). Throws as sum().
    [[nodiscard]] std::vector<double> shares(const Mask* mask = nullptr) const;
};

}  // namespace tfs
