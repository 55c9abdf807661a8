#pragma once
// The similarity variants behind makeMetric(). Each factory throws InputError for invalid
// options (validateOptions).
//
//   edge           (default) the contour comparison made continuous and corrected for chance:
//                  each source Canny edge pixel inside the mask earns the target's strongest
//                  grey gradient within the paper's window (3 x 3 at 256 px) relative to its
//                  own, capped at 1; the mean, minus what the same edges displaced by 12 px earn
//                  (what an image this dense in gradients matches by chance), over the room
//                  that chance leaves (Cohen's kappa; the room floored at 1/4). Source, or any
//                  image holding its contours and more, -> 1, noise and blank -> 0, a 1 px shift
//                  (2 px at 512) -> ~1, an edge at half its contrast -> 0.5. Sources with little
//                  contour (fewer edge pixels than sqrt(mask area)) are judged partly or wholly
//                  by appearance: 1 - mean |grey difference| / the source's mean contrast
//                  against the background (MetricOptions::background).
//   contour        fraction of the source's Canny edge pixels inside the mask that have
//                  a target edge pixel within the tolerance window: the source edge map tested
//                  against the dilated target edge map. Blank target -> 0, identical -> 1,
//                  contours shifted by up to the window radius (1 px at 256, 2 px at 512) -> 1.
//   contour-paper  the paper's eq. (5)-(7) literally: K, K' = Gaussian-blurred 8-bit edge maps
//                  (window size, OpenCV's default sigma for it), S = fraction of source edge
//                  pixels inside the mask with |K - K'| < threshold. Has a floor: an isolated or
//                  ragged edge pixel blurs to under 80, so a blank target matches it.
//   ssim           mean SSIM (Wang et al. 2004: 11x11 Gaussian, sigma 1.5, K1 0.01, K2 0.03)
//                  of the grey images over the mask, clamped to [0, 1] (anti-correlated
//                  structure counts as no similarity).
//   hybrid         for fuzzy features without contours: edgeWeight * contour
//                  + (1 - edgeWeight) * (1 - mean |G - G'| / 255 over the mask), G, G' the grey
//                  images smoothed over the tolerance window. A source with no edges in its mask
//                  is scored by the intensity term alone, so it stays scorable.
//
// The contour metrics refuse (score() throws InputError) a source with no edge pixels in its
// mask; ssim and hybrid score any source; edge refuses only a source blank inside its mask.
#include <memory>

#include "tfs/similarity/metric.h"

namespace tfs {

enum class ContourVariant { Dilated, Paper };

std::unique_ptr<SimilarityMetric> makeContourMetric(const MetricOptions& options,
                                                    ContourVariant variant);
std::unique_ptr<SimilarityMetric> makeSsimMetric(const MetricOptions& options);
std::unique_ptr<SimilarityMetric> makeHybridMetric(const MetricOptions& options);
std::unique_ptr<SimilarityMetric> makeEdgeMetric(const MetricOptions& options);

}  // namespace tfs
