#pragma once
// The colour reduction for animated GIFs: one median-cut palette for the whole animation (so
// colours do not flicker from frame to frame) and Floyd-Steinberg error diffusion onto it.
#include <array>
#include <cstdint>
#include <vector>

#include "tfs/core/image.h"

namespace tfs::video {

struct Palette {
    std::vector<std::array<std::uint8_t, 3>> colors;  ///< at most 256
};

/// Median cut over a 5-bit-per-channel histogram of (a sample of) all frames' pixels.
Palette medianCutPalette(const std::vector<const Image*>& frames, int maxColors = 256);

/// Maps `image` onto `palette` with serpentine Floyd-Steinberg dithering; `indices` gets one byte
/// per pixel, rows `stride` bytes apart.
void ditherToPalette(const Image& image, const Palette& palette, std::uint8_t* indices, int stride);

}  // namespace tfs::video
