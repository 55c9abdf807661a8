#include "tfs/selection/overlay.h"

#include "cv_bridge.h"

namespace tfs {

using namespace selection_detail;

Image maskOverlay(const Image& image, const Mask& mask, Rgb8 tint, double opacity, Rgb8 outline) {
    requireSize(mask, image.width, image.height, "mask");
    Image out = image;
    const auto selected = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < mask.width && y < mask.height &&
               mask.values[std::size_t(y) * mask.width + x] != 0;
    };
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const int v = mask.values[std::size_t(y) * mask.width + x];
            if (!v) continue;
            std::uint8_t* p = out.pixel(x, y);
            const bool edge = !selected(x - 1, y) || !selected(x + 1, y) || !selected(x, y - 1) ||
                              !selected(x, y + 1);
            const double t = opacity * v / 255.0;
            for (int c = 0; c < 3; ++c)
                p[c] = edge ? outline[c] : std::uint8_t(p[c] + t * (tint[c] - p[c]) + 0.5);
        }
    return out;
}

Image paintMask(const Image& image, const Mask& mask, Rgb8 colour) {
    requireSize(mask, image.width, image.height, "mask");
    Image out = image;
    for (std::size_t i = 0; i < mask.values.size(); ++i)
        if (mask.values[i])
            for (int c = 0; c < 3; ++c) out.rgb[3 * i + c] = colour[c];
    return out;
}

}  // namespace tfs
