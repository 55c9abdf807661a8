#pragma once
// The grey and edge images every metric starts from, as plain 8-bit buffers (no OpenCV types),
// so the studio can show exactly the edge maps the optimizer compares.
#include <cstdint>
#include <vector>

#include "tfs/core/image.h"

namespace tfs {

/// An 8-bit single-channel image, row-major, top row first.
struct GreyImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> values;

    GreyImage() = default;
    GreyImage(int w, int h) : width(w), height(h), values(static_cast<std::size_t>(w) * h, 0) {}
};

/// Grey with OpenCV's BGR->grey weights, Y = 0.299 R + 0.587 G + 0.114 B (fixed point, rounded).
GreyImage toGrey(const Image& image);

/// Canny edges (aperture 3, L1 gradient): 255 on an edge pixel, 0 elsewhere.
GreyImage cannyEdges(const GreyImage& grey, double lowThreshold = 50.0,
                     double highThreshold = 150.0);
/// The same into `edges` (not `grey` itself), reusing its buffer.
void cannyEdges(const GreyImage& grey, GreyImage& edges, double lowThreshold, double highThreshold);

/// Row-major indices of the non-zero pixels of `edges` that the mask selects (all of them when
/// mask is null). The mask must have the size of `edges` (not checked here).
std::vector<std::int32_t> edgeIndices(const GreyImage& edges, const Mask* mask);

}  // namespace tfs
