#include "tfs/export/comparison.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "tfs/core/error.h"
#include "tfs/core/parallel.h"

namespace tfs::video {

namespace {

constexpr int kGap = 8;
constexpr std::uint8_t kPaper = 255;

/// Area-averaged downscale to `width` (aspect kept); the plot's thin lines survive as grey.
Image shrinkToWidth(const Image& in, int width) {
    if (in.width <= width || in.width == 0) return in;
    const double f = static_cast<double>(in.width) / width;
    const int height = std::max(1, static_cast<int>(std::lround(in.height / f)));
    Image out(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int x0 = static_cast<int>(x * f),
                      x1 = std::max(x0 + 1, static_cast<int>((x + 1) * f));
            const int y0 = static_cast<int>(y * f),
                      y1 = std::max(y0 + 1, static_cast<int>((y + 1) * f));
            double sum[3] = {0, 0, 0};
            int n = 0;
            for (int yy = y0; yy < std::min(y1, in.height); ++yy)
                for (int xx = x0; xx < std::min(x1, in.width); ++xx, ++n)
                    for (int c = 0; c < 3; ++c) sum[c] += in.pixel(xx, yy)[c];
            for (int c = 0; c < 3; ++c)
                out.pixel(x, y)[c] =
                    static_cast<std::uint8_t>(std::lround(sum[c] / std::max(n, 1)));
        }
    return out;
}

void blit(Image& dst, const Image& src, int x0, int y0) {
    for (int y = 0; y < src.height && y0 + y < dst.height; ++y)
        std::copy_n(src.pixel(0, y),
                    static_cast<std::size_t>(std::min(src.width, dst.width - x0)) * 3,
                    dst.pixel(x0, y0 + y));
}

}  // namespace

const char* columnTitle(timeline::TweenMethod method) {
    switch (method) {
        case timeline::TweenMethod::Linear:
            return kLinearLabel;
        case timeline::TweenMethod::OptimalTransport:
            return kTransportLabel;
        default:
            return kSimilarityLabel;
    }
}

Image comparisonFrame(const std::vector<Image>& panels, const std::vector<std::string>& titles,
                      const Image& plot, const Caption& caption, double progress,
                      const OverlaySettings& overlay, const text::Font& titleFont,
                      const text::Font& captionFont) {
    if (panels.empty()) throw Error("comparison without panels");
    if (titles.size() != panels.size()) throw Error("comparison titles and panels differ");
    const int pw = panels[0].width, ph = panels[0].height;
    for (const Image& p : panels)
        if (p.width != pw || p.height != ph) throw Error("comparison panels differ in size");
    const int n = static_cast<int>(panels.size());
    const int row = n * pw + (n - 1) * kGap;
    const Image chart = shrinkToWidth(plot, row);
    const int title = titleFont.measure(kLinearLabel).height() + 10;
    const int bar = overlay.progressBar ? 12 : 0;  // the thickest bar and a margin
    int width = row, height = title + ph + kGap + chart.height + bar;
    width += width % 2;
    height += height % 2;
    Image out(width, height);
    std::fill(out.rgb.begin(), out.rgb.end(), kPaper);
    const int baseline = (title + titleFont.measure(kLinearLabel).ascent) / 2;
    for (int k = 0; k < n; ++k) {
        const int x0 = k * (pw + kGap);
        titleFont.draw(out, x0 + pw / 2, baseline, titles[static_cast<std::size_t>(k)],
                       {40, 40, 40}, text::Align::Center);
        Image panel = panels[static_cast<std::size_t>(k)];
        if (overlay.captions) drawCaption(panel, caption, captionFont);
        blit(out, panel, x0, title);
    }
    blit(out, chart, (width - chart.width) / 2, title + ph + kGap);
    if (overlay.progressBar) drawProgressBar(out, progress);
    return out;
}

int writeComparison(const timeline::Animation& animation,
                    const std::vector<ComparisonColumn>& columns, const Image& plot,
                    const std::vector<double>& durations, const std::filesystem::path& out,
                    const ComparisonSettings& settings) {
    if (columns.empty()) throw InputError(out.string(), "a comparison needs at least one tween");
    const timeline::Sequence& first = *columns.front().sequence;
    std::vector<std::string> titles;
    for (const ComparisonColumn& c : columns) {
        titles.push_back(c.title);
        if (c.sequence->frames.size() != first.frames.size())
            throw InputError(out.string(),
                             "the tweens have " + std::to_string(first.frames.size()) + " and " +
                                 std::to_string(c.sequence->frames.size()) + " frames");
    }
    const int count = static_cast<int>(first.frames.size());
    std::vector<std::string> labels;
    for (const timeline::Keyframe& k : animation.keyframes) labels.push_back(k.label);
    const std::vector<Caption> captions = captionTrack(labels, first);
    const std::vector<double> fractions = progressFractions(durations);
    const int workers = std::min(resolveThreads(settings.pipeline.workers), std::max(count, 1));
    struct Fonts {
        text::Font title, caption;
    };
    std::vector<std::optional<Fonts>> fonts(static_cast<std::size_t>(workers));
    const int panelHeight = count > 0 ? first.frames[0].image.height : 0;
    auto panelsAt = [&](std::size_t k) {
        std::vector<Image> panels;
        for (const ComparisonColumn& c : columns) panels.push_back(c.sequence->frames[k].image);
        return panels;
    };
    const FrameMaker make = [&](int j, int w) {
        auto& f = fonts[static_cast<std::size_t>(w)];
        if (!f)
            f.emplace(Fonts{text::Font(std::max(12, panelHeight / 16)),
                            text::Font(captionFontHeight(panelHeight))});
        const auto k = static_cast<std::size_t>(j);
        return comparisonFrame(panelsAt(k), titles, plot, captions[k], fractions[k],
                               settings.overlay, f->title, f->caption);
    };
    EncoderSettings encoder = settings.encoder;
    if (count > 0) {
        // The layout decides the size: compose frame 0 once to learn it.
        text::Font title(std::max(12, panelHeight / 16)), caption(captionFontHeight(panelHeight));
        const Image composed = comparisonFrame(panelsAt(0), titles, plot, captions[0], 0,
                                               settings.overlay, title, caption);
        encoder.width = composed.width;
        encoder.height = composed.height;
    }
    PipelineOptions pipeline = settings.pipeline;
    pipeline.workers = workers;
    pipeline.progressBar = settings.overlay.progressBar;
    return encodeFrames(count, make, durations, out, encoder, pipeline);
}

}  // namespace tfs::video
