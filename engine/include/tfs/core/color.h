#pragma once
// CIELAB, the perceptual space the timeline measures image change in and the blend energy
// measures progress between two images in.
#include <array>
#include <cstdint>
#include <vector>

#include "tfs/core/image.h"

namespace tfs {

/// sRGB (8-bit, D65) to CIELAB (L* 0..100).
std::array<double, 3> srgbToLab(std::uint8_t r, std::uint8_t g, std::uint8_t b);

/// Mean CIE76 delta E over the pixels. Throws Error when the sizes differ.
double meanLabDifference(const Image& a, const Image& b);

/// L*, a*, b* per pixel (3 floats each, row-major) through OpenCV's table-driven 8-bit
/// conversion: within about 0.5 of srgbToLab, fast enough to run on every candidate of a search.
std::vector<float> toLab(const Image& image);

}  // namespace tfs
