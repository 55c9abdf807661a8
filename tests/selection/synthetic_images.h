#pragma once
// Synthetic images with a known object for the selection tests: a textured disk on a textured
// background, seeded so every run sees the same pixels.
#include <array>
#include <cmath>
#include <random>

#include "tfs/core/image.h"

namespace tfs::test {

struct DiskScene {
    Image image;
    Mask truth;  ///< the disk's pixels
    int cx, cy, r;
};

/// A disk of colour `inside` (per-pixel noise +- `noise`) on `outside`, plus faint stripes on
/// the background so that it is not flat.
inline DiskScene diskScene(int size, int cx, int cy, int r, std::array<int, 3> inside,
                           std::array<int, 3> outside, int noise, unsigned seed) {
    DiskScene s{Image(size, size), Mask(size, size), cx, cy, r};
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> jitter(-noise, noise);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const bool in = (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r;
            const int stripe = in ? 0 : static_cast<int>(12 * std::sin(x * 0.15 + y * 0.05));
            std::uint8_t* p = s.image.pixel(x, y);
            for (int c = 0; c < 3; ++c) {
                const int v = (in ? inside[c] : outside[c]) + stripe + jitter(rng);
                p[c] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
            }
            s.truth.values[std::size_t(y) * size + x] = in ? 255 : 0;
        }
    return s;
}

}  // namespace tfs::test
