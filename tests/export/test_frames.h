#pragma once
// Frames with content an encoder meets in practice: smooth shading with sharp edges (a lit
// ball over a gradient, a bright bar), moving a little from frame to frame; and PSNR.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tfs/core/image.h"

namespace tfs::test {

inline Image shadedFrame(int w, int h, int t) {
    Image img(w, h);
    const double cx = w * (0.4 + 0.02 * t), cy = h * 0.5, r = std::min(w, h) * 0.3;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.pixel(x, y);
            double v[3] = {40.0 + 120.0 * x / w, 30.0 + 60.0 * y / h, 90.0};
            const double dx = (x - cx) / r, dy = (y - cy) / r, d2 = dx * dx + dy * dy;
            if (d2 < 1.0) {  // a lit sphere, like a rendered bone surface
                const double shade =
                    0.25 + 0.75 * std::sqrt(1.0 - d2) * (0.6 - 0.4 * dx - 0.3 * dy);
                v[0] = 240.0 * shade + 10;
                v[1] = 220.0 * shade + 10;
                v[2] = 190.0 * shade + 10;
            }
            if (x > w * 0.8 && y > h * 0.15 && y < h * 0.35) v[0] = v[1] = v[2] = 235.0;
            for (int c = 0; c < 3; ++c)
                p[c] = static_cast<std::uint8_t>(std::clamp(std::lround(v[c]), 0L, 255L));
        }
    return img;
}

/// Peak signal-to-noise ratio in dB over the top-left a.width x a.height region of b.
inline double psnr(const Image& a, const Image& b) {
    double se = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double d = double(a.pixel(x, y)[c]) - b.pixel(x, y)[c];
                se += d * d;
            }
    const double mse = se / (3.0 * a.width * a.height);
    return mse == 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace tfs::test
