#include "gif_palette.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace tfs::video {
namespace {

constexpr int kBins = 32;  // per channel: 5 bits

struct Entry {
    std::array<std::uint8_t, 3> bin;
    std::uint64_t count;
};

struct Box {
    std::size_t begin, end;  // into the entry list
    std::uint64_t weight;
};

// The channel of widest extent in entries [b, e) and that extent.
std::pair<int, int> widestChannel(const std::vector<Entry>& entries, const Box& box) {
    std::array<int, 3> lo{kBins, kBins, kBins}, hi{-1, -1, -1};
    for (std::size_t i = box.begin; i < box.end; ++i)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min<int>(lo[c], entries[i].bin[c]);
            hi[c] = std::max<int>(hi[c], entries[i].bin[c]);
        }
    int best = 0;
    for (int c = 1; c < 3; ++c)
        if (hi[c] - lo[c] > hi[best] - lo[best]) best = c;
    return {best, hi[best] - lo[best]};
}

}  // namespace

Palette medianCutPalette(const std::vector<const Image*>& frames, int maxColors) {
    std::vector<std::uint64_t> histogram(kBins * kBins * kBins, 0);
    std::size_t pixels = 0;
    for (const Image* f : frames) pixels += static_cast<std::size_t>(f->width) * f->height;
    // About four million samples are plenty for a 32768-bin histogram.
    const std::size_t step = std::max<std::size_t>(1, pixels / 4'000'000);
    for (const Image* f : frames)
        for (std::size_t i = 0; i * 3 < f->rgb.size(); i += step) {
            const std::uint8_t* p = f->rgb.data() + i * 3;
            ++histogram[(p[0] >> 3) * kBins * kBins + (p[1] >> 3) * kBins + (p[2] >> 3)];
        }
    std::vector<Entry> entries;
    for (int i = 0; i < kBins * kBins * kBins; ++i)
        if (histogram[i])
            entries.push_back({{static_cast<std::uint8_t>(i / (kBins * kBins)),
                                static_cast<std::uint8_t>(i / kBins % kBins),
                                static_cast<std::uint8_t>(i % kBins)},
                               histogram[i]});
    Palette palette;
    if (entries.empty()) {
        palette.colors.push_back({0, 0, 0});
        return palette;
    }
    std::vector<Box> boxes{{0, entries.size(), 0}};
    for (const Entry& e : entries) boxes[0].weight += e.count;
    while (static_cast<int>(boxes.size()) < maxColors) {
        // Split the box with the most pixels that still spans more than one bin; weighting by
        // population (not volume) spends colours where the image has its pixels.
        int pick = -1;
        std::uint64_t bestScore = 0;
        for (std::size_t b = 0; b < boxes.size(); ++b) {
            if (boxes[b].end - boxes[b].begin < 2) continue;
            const auto [channel, extent] = widestChannel(entries, boxes[b]);
            const std::uint64_t score = boxes[b].weight * static_cast<std::uint64_t>(extent + 1);
            if (extent > 0 && score > bestScore) {
                bestScore = score;
                pick = static_cast<int>(b);
            }
        }
        if (pick < 0) break;
        Box& box = boxes[pick];
        const int channel = widestChannel(entries, box).first;
        std::sort(
            entries.begin() + box.begin, entries.begin() + box.end,
            [channel](const Entry& a, const Entry& b) { return a.bin[channel] < b.bin[channel]; });
        std::uint64_t half = 0, acc = 0;
        for (std::size_t i = box.begin; i < box.end; ++i) half += entries[i].count;
        half /= 2;
        std::size_t cut = box.begin + 1;
        for (std::size_t i = box.begin; i + 1 < box.end; ++i) {
            acc += entries[i].count;
            cut = i + 1;
            if (acc >= half) break;
        }
        Box upper{cut, box.end, 0}, lower{box.begin, cut, 0};
        for (std::size_t i = lower.begin; i < lower.end; ++i) lower.weight += entries[i].count;
        upper.weight = box.weight - lower.weight;
        box = lower;
        boxes.push_back(upper);
    }
    for (const Box& box : boxes) {
        std::array<double, 3> sum{};
        for (std::size_t i = box.begin; i < box.end; ++i)
            for (int c = 0; c < 3; ++c) sum[c] += (entries[i].bin[c] * 8 + 4.0) * entries[i].count;
        std::array<std::uint8_t, 3> color{};
        for (int c = 0; c < 3; ++c)
            color[c] = static_cast<std::uint8_t>(
                std::clamp(std::lround(sum[c] / static_cast<double>(box.weight)), 0L, 255L));
        palette.colors.push_back(color);
    }
    return palette;
}

void ditherToPalette(const Image& image, const Palette& palette, std::uint8_t* indices,
                     int stride) {
    const int w = image.width, h = image.height;
    // Nearest palette entry per 6-bit cell, found on first use.
    constexpr int kCells = 64;
    std::vector<std::int16_t> cache(kCells * kCells * kCells, -1);
    auto nearest = [&](int r, int g, int b) {
        const int key = (r >> 2) * kCells * kCells + (g >> 2) * kCells + (b >> 2);
        if (cache[key] >= 0) return cache[key];
        int best = 0, bestDist = std::numeric_limits<int>::max();
        for (std::size_t i = 0; i < palette.colors.size(); ++i) {
            const auto& c = palette.colors[i];
            const int dr = c[0] - r, dg = c[1] - g, db = c[2] - b;
            const int d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;  // rough perceptual weights
            if (d < bestDist) {
                bestDist = d;
                best = static_cast<int>(i);
            }
        }
        return cache[key] = static_cast<std::int16_t>(best);
    };
    // Error rows for this line and the next, with a pixel of margin on both sides.
    std::vector<float> cur((w + 2) * 3, 0.0f), next((w + 2) * 3, 0.0f);
    for (int y = 0; y < h; ++y) {
        const bool leftToRight = y % 2 == 0;
        std::fill(next.begin(), next.end(), 0.0f);
        for (int i = 0; i < w; ++i) {
            const int x = leftToRight ? i : w - 1 - i;
            const int dir = leftToRight ? 1 : -1;
            const std::uint8_t* p = image.pixel(x, y);
            std::array<int, 3> want{};
            for (int c = 0; c < 3; ++c)
                want[c] =
                    std::clamp(static_cast<int>(std::lround(p[c] + cur[(x + 1) * 3 + c])), 0, 255);
            const int index = nearest(want[0], want[1], want[2]);
            indices[static_cast<std::size_t>(y) * stride + x] = static_cast<std::uint8_t>(index);
            for (int c = 0; c < 3; ++c) {
                // Damped a little (15/16 of the error) so that flat areas stay calm.
                const float err = (want[c] - palette.colors[index][c]) * (15.0f / 16.0f);
                cur[(x + 1 + dir) * 3 + c] += err * 7.0f / 16.0f;
                next[(x + 1 - dir) * 3 + c] += err * 3.0f / 16.0f;
                next[(x + 1) * 3 + c] += err * 5.0f / 16.0f;
                next[(x + 1 + dir) * 3 + c] += err * 1.0f / 16.0f;
            }
        }
        std::swap(cur, next);
    }
}

}  // namespace tfs::video
