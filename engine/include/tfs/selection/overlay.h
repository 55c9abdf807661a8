#pragma once
// Showing a selection on its image: a tinted mask with its outline, strokes painted on top (the
// paper's figures use yellow strokes for inside, blue for outside). For the GUI and the docs.
#include <array>
#include <cstdint>

#include "tfs/core/image.h"

namespace tfs {

using Rgb8 = std::array<std::uint8_t, 3>;

inline constexpr Rgb8 kForegroundStroke{255, 220, 0};   ///< yellow
inline constexpr Rgb8 kBackgroundStroke{40, 110, 255};  ///< blue

/// The image with selected pixels blended toward `tint` by opacity * value / 255 and the
/// boundary of the selection (non-zero pixels next to zero ones) drawn in `outline`.
/// Throws InputError when the sizes differ.
Image maskOverlay(const Image& image, const Mask& mask, Rgb8 tint = {255, 60, 60},
                  double opacity = 0.35, Rgb8 outline = {255, 255, 255});

/// A copy of the image with the mask's non-zero pixels set to `colour`.
/// Throws InputError when the sizes differ.
Image paintMask(const Image& image, const Mask& mask, Rgb8 colour);

}  // namespace tfs
