#pragma once
// Selection masks beyond core's rectangles: ellipses, brush strokes, mask algebra, feathering,
// and grey-level PNG round trips. Masks are 8-bit, 0 = unselected, 255 = fully selected; a
// feathered mask holds grey levels in between.
//
// Scoring: the similarity metrics treat any non-zero value as selected, and readMaskPng (which the
// edit specs use) selects values > 127. A feathered mask therefore has to be thresholded before it
// scores: thresholdMask(m) (>= 128) gives back the hard mask it was feathered from, exactly,
// because featherMask puts the 50 % level on the original boundary.
#include <filesystem>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/core/mask_ops.h"

namespace tfs {

/// A pixel position, top-left origin (x to the right, y down).
struct PixelPoint {
    int x = 0;
    int y = 0;
    friend bool operator==(const PixelPoint&, const PixelPoint&) = default;
};

/// A width x height mask selecting the ellipse inscribed in the rectangle (clipped to the image).
/// Throws InputError when the rectangle is empty or lies entirely outside the image.
Mask ellipseMask(int width, int height, const PixelRect& box);

/// The pixels a round brush of `radius` (>= 0; 0 = one pixel wide) covers along the polyline
/// (a single point paints a dot). Throws InputError when radius < 0 or `points` is empty.
Mask strokeMask(int width, int height, const std::vector<PixelPoint>& points, int radius);

enum class MaskOp {
    Add,        ///< union: max(a, b)
    Subtract,   ///< a without b: min(a, 255 - b)
    Intersect,  ///< min(a, b)
};

/// Combines two masks of one size pixel by pixel; grey levels combine as fuzzy sets (above), so
/// on hard masks these are the usual set operations. Throws InputError when the sizes differ.
Mask combineMasks(const Mask& a, const Mask& b, MaskOp op);

/// 255 - value: the fuzzy complement (core's invertMask is the hard one: non-zero -> 0).
Mask complementMask(const Mask& mask);

/// Softens the boundary over `radius` pixels either side: a linear ramp of the signed Euclidean
/// distance to the boundary, 255 at `radius` px inside, 0 at `radius` px outside, and >= 128
/// exactly on the originally selected pixels. radius 0 returns the mask as 0/255.
/// Throws InputError when radius < 0.
Mask featherMask(const Mask& mask, int radius);

/// 255 where value >= level, else 0. level 128 undoes featherMask (see above).
Mask thresholdMask(const Mask& mask, int level = 128);

/// |a and b| / |a or b| over non-zero pixels; 1 when both are empty. Throws InputError when the
/// sizes differ.
double maskIoU(const Mask& a, const Mask& b);

/// Writes the mask's grey levels (as a grey RGB PNG: core's writePng(Mask) stores 0/255 only).
/// Throws InputError naming the path when it is not writable or the mask is empty.
void saveMask(const std::filesystem::path& path, const Mask& mask);
/// Reads a PNG's grey levels as they are (the largest channel of a colour PNG), unlike
/// readMaskPng, which thresholds at 127. Throws InputError when missing or unreadable.
Mask loadSoftMask(const std::filesystem::path& path);

}  // namespace tfs
