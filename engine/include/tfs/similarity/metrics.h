#pragma once
// The similarity variants behind makeMetric(). Each factory throws InputError for invalid
// options (validateOptions).
//
//   contour        (default) fraction of the source's Canny edge pixels inside the mask that have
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
// mask; ssim and hybrid score any source.
#include <memory>

#include "tfs/similarity/metric.h"

namespace tfs {

enum class ContourVariant { Dilated, Paper };

std::unique_ptr<SimilarityMetric> makeContourMetric(const MetricOptions& options,
                                                    ContourVariant variant);
std::unique_ptr<SimilarityMetric> makeSsimMetric(const MetricOptions& options);
std::unique_ptr<SimilarityMetric> makeHybridMetric(const MetricOptions& options);

}  // namespace tfs
