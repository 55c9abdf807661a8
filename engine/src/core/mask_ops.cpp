#include "tfs/core/mask_ops.h"

#include <algorithm>
#include <string>

#include "tfs/core/error.h"

namespace tfs {

Mask rectangleMask(int width, int height, const PixelRect& rect) {
    const auto [x, y, w, h] = rect;
    if (w <= 0 || h <= 0)
        throw InputError("rectangle " + std::to_string(w) + "x" + std::to_string(h) +
                         " is empty (width and height must be positive)");
    const int x0 = std::max(0, x), y0 = std::max(0, y);
    const int x1 = std::min(width, x + w), y1 = std::min(height, y + h);
    if (x0 >= x1 || y0 >= y1)
        throw InputError("rectangle [" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                         std::to_string(w) + ", " + std::to_string(h) + "] lies outside the " +
                         std::to_string(width) + "x" + std::to_string(height) + " image");
    Mask m(width, height);
    for (int r = y0; r < y1; ++r)
        std::fill_n(m.values.begin() + static_cast<std::ptrdiff_t>(r) * width + x0, x1 - x0, 255);
    return m;
}

Mask resizeMask(const Mask& mask, int width, int height) {
    if (mask.width == width && mask.height == height) return mask;
    Mask out(width, height);
    for (int y = 0; y < height; ++y) {
        const int sy =
            std::min(mask.height - 1, static_cast<int>((y + 0.5) * mask.height / height));
        for (int x = 0; x < width; ++x) {
            const int sx =
                std::min(mask.width - 1, static_cast<int>((x + 0.5) * mask.width / width));
            out.values[static_cast<std::size_t>(y) * width + x] =
                mask.values[static_cast<std::size_t>(sy) * mask.width + sx];
        }
    }
    return out;
}

Mask invertMask(const Mask& mask) {
    Mask out = mask;
    for (auto& v : out.values) v = v ? 0 : 255;
    return out;
}

}  // namespace tfs
