#include "tfs/export/overlay.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace tfs::video {

std::vector<Caption> captionTrack(const std::vector<std::string>& labels,
                                  const timeline::Sequence& sequence) {
    auto label = [&labels](std::size_t k) { return k < labels.size() ? labels[k] : std::string(); };
    std::vector<Caption> out;
    out.reserve(sequence.frames.size());
    for (const timeline::Frame& f : sequence.frames) {
        // Segment s runs from keyframe s (step 0) to keyframe s + 1 (step N).
        const double t = f.steps > 0 ? static_cast<double>(f.step) / f.steps : 0.0;
        const std::size_t first = static_cast<std::size_t>(f.segment);
        Caption c;
        c.text = t < 0.5 ? label(first) : label(first + 1);
        c.opacity = f.keyframe ? 1.0 : std::clamp(std::abs(1.0 - 2.0 * t), 0.0, 1.0);
        out.push_back(c);
    }
    return out;
}

Band progressBand(int /*width*/, int height) {
    const int h = std::clamp(height / 90, 2, 8);
    return {height - h, height};
}

Band captionBand(int width, int height) {
    const Band bar = progressBand(width, height);
    const int h = std::max(12, static_cast<int>(std::lround(height * 0.11)));
    return {std::max(0, bar.top - h), bar.top};
}

int captionFontHeight(int height) {
    const int band = captionBand(1, height).bottom - captionBand(1, height).top;
    return std::max(9, band * 6 / 10);
}

int overlayBottomRows(const OverlaySettings& settings, int width, int height) {
    if (settings.captions) return height - captionBand(width, height).top;
    if (settings.progressBar) return height - progressBand(width, height).top;
    return 0;
}

void drawCaption(Image& image, const Caption& caption, const text::Font& font) {
    const double a = std::clamp(caption.opacity, 0.0, 1.0);
    if (caption.text.empty() || a <= 0) return;
    const Band band = captionBand(image.width, image.height);
    const int rows = band.bottom - band.top;
    if (rows <= 0) return;
    Image strip(image.width, rows);
    std::copy_n(image.pixel(0, band.top), strip.rgb.size(), strip.rgb.begin());
    const Image original = strip;
    for (std::uint8_t& v : strip.rgb) v = static_cast<std::uint8_t>(v * 0.35);
    // A label wider than the frame is drawn with a smaller face rather than cut off.
    const int room = std::max(1, image.width - 2 * std::max(2, image.width / 40));
    std::optional<text::Font> smaller;
    const text::Font* face = &font;
    if (const int wide = font.measure(caption.text).width; wide > room)
        face = &smaller.emplace(std::max(6, font.pixelHeight() * room / wide));
    const text::TextExtent e = face->measure(caption.text);
    const int baseline = (rows + e.ascent - e.descent) / 2;
    face->draw(strip, image.width / 2, baseline, caption.text, {255, 255, 255},
               text::Align::Center);
    std::uint8_t* dst = image.pixel(0, band.top);
    for (std::size_t i = 0; i < strip.rgb.size(); ++i)
        dst[i] =
            static_cast<std::uint8_t>(std::lround(original.rgb[i] * (1.0 - a) + strip.rgb[i] * a));
}

void drawProgressBar(Image& image, double fraction) {
    const Band band = progressBand(image.width, image.height);
    const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * image.width));
    for (int y = std::max(0, band.top); y < band.bottom; ++y)
        for (int x = 0; x < image.width; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            if (x < filled) {
                p[0] = 240, p[1] = 200, p[2] = 90;
            } else {
                p[0] = p[1] = p[2] = 60;
            }
        }
}

std::vector<double> progressFractions(const std::vector<double>& durations) {
    const double total = std::accumulate(durations.begin(), durations.end(), 0.0);
    std::vector<double> out;
    double start = 0;
    for (double d : durations) {
        out.push_back(total > 0 ? (start + 0.5 * d) / total : 0.0);
        start += d;
    }
    return out;
}

}  // namespace tfs::video
