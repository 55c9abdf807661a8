#pragma once
// Building and adapting selection masks (the editing tools make richer ones in the engine's
// selection code; these are the pieces every edit needs).
#include <array>

#include "tfs/core/image.h"

namespace tfs {

/// x, y, width, height in pixels, top-left origin.
using PixelRect = std::array<int, 4>;

/// A width x height mask selecting the rectangle (clipped to the image).
/// Throws InputError when the rectangle is empty or lies entirely outside the image.
Mask rectangleMask(int width, int height, const PixelRect& rect);

/// Nearest-neighbour resize (a mask drawn on a 512 px image applied at 256 px).
Mask resizeMask(const Mask& mask, int width, int height);

/// Selected <-> unselected.
Mask invertMask(const Mask& mask);

}  // namespace tfs
