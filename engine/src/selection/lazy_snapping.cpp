#include "tfs/selection/lazy_snapping.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>

#include "cv_bridge.h"
#include "superpixels.h"
#include "tfs/core/error.h"
#include "tfs/selection/max_flow.h"

namespace tfs {

using namespace selection_detail;

namespace {

constexpr std::uint8_t kNone = 0, kForeground = 1, kBackground = 2;
constexpr double kHard = 1e12;  // a terminal link no cut can afford

/// k-means centres of the mean colours of the regions fixed to one side. Region means, not
/// pixels: the cut compares region means, and noise that averages out in a region would
/// otherwise spread the clusters over both sides' colours.
cv::Mat sideColours(const Superpixels& r, const std::vector<int>& fixed, int side, int clusters) {
    std::vector<cv::Vec3f> samples;
    for (int i = 0; i < r.count(); ++i)
        if (fixed[i] == side) samples.emplace_back(r.mean[i][0], r.mean[i][1], r.mean[i][2]);
    const int k = std::min<int>(clusters, static_cast<int>(samples.size()));
    cv::Mat data(static_cast<int>(samples.size()), 3, CV_32F, samples.data());
    cv::Mat assignment, centres;
    // k-means++ draws from OpenCV's per-thread RNG: seed it so that results repeat.
    cv::theRNG().state = 0x5eed;
    cv::kmeans(data, k, assignment,
               cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 10, 0.5), 1,
               cv::KMEANS_PP_CENTERS, centres);
    return centres;
}

double nearest(const cv::Mat& centres, const std::array<float, 3>& c) {
    double best = std::numeric_limits<double>::max();
    for (int i = 0; i < centres.rows; ++i) {
        const float* m = centres.ptr<float>(i);
        const double d0 = c[0] - m[0], d1 = c[1] - m[1], d2 = c[2] - m[2];
        best = std::min(best, d0 * d0 + d1 * d1 + d2 * d2);
    }
    return std::sqrt(best);
}

}  // namespace

struct LazySnapping::Impl {
    LazySnappingOptions options;
    Superpixels regions;                // all the image the cuts need
    double beta = 0.0;                  // contrast scale: 1 / (2 <|C_a - C_b|^2>) over borders
    std::vector<std::uint8_t> strokes;  // per pixel: kNone, kForeground, kBackground
    Mask result;
};

LazySnapping::LazySnapping(const Image& image, const LazySnappingOptions& options)
    : impl_(std::make_unique<Impl>()) {
    if (image.empty()) throw InputError("lazy snapping needs a non-empty image");
    if (options.regionSize < 1 || options.colourClusters < 1 || !(options.smoothness >= 0.0))
        throw InputError(
            "lazy snapping: region size and colour clusters must be at least 1, smoothness >= 0");
    Impl& s = *impl_;
    s.options = options;
    s.regions = makeSuperpixels(toBgr(image), options.regionSize);
    double total = 0.0, length = 0.0;
    for (const auto& b : s.regions.borders) total += b.colour2 * b.length, length += b.length;
    s.beta = total > 0.0 ? length / (2.0 * total) : 0.0;
    reset();
}

LazySnapping::~LazySnapping() = default;
LazySnapping::LazySnapping(LazySnapping&&) noexcept = default;
LazySnapping& LazySnapping::operator=(LazySnapping&&) noexcept = default;

void LazySnapping::reset() {
    impl_->strokes.assign(impl_->regions.label.size(), kNone);
    impl_->result = Mask();
}

const Mask& LazySnapping::mask() const { return impl_->result; }

const Mask& LazySnapping::update(const Mask& foreground, const Mask& background) {
    Impl& s = *impl_;
    const int w = s.regions.width, h = s.regions.height;
    if (!foreground.empty()) requireSize(foreground, w, h, "foreground stroke mask");
    if (!background.empty()) requireSize(background, w, h, "background stroke mask");
    std::vector<std::uint8_t> strokes = s.strokes;
    for (std::size_t i = 0; i < strokes.size(); ++i) {
        if (!background.empty() && background.values[i]) strokes[i] = kBackground;
        if (!foreground.empty() && foreground.values[i]) strokes[i] = kForeground;
    }
    const auto painted = [&](std::uint8_t which) {
        return std::count(strokes.begin(), strokes.end(), which);
    };
    if (painted(kForeground) == 0)
        throw InputError("no foreground strokes: paint inside the feature");
    if (painted(kBackground) == 0)
        throw InputError("no background strokes: paint outside the feature");

    // Li et al.'s energy on the regions: E1 = the distance of a region's mean colour to the
    // nearest foreground stroke colour, against the nearest background one; painted regions are
    // fixed; E2 = the border length times exp(-beta |C_a - C_b|^2), so cuts follow contrast.
    const Superpixels& r = s.regions;
    std::vector<int> fgPixels(r.count(), 0), bgPixels(r.count(), 0);
    for (std::size_t i = 0; i < strokes.size(); ++i) {
        if (strokes[i] == kForeground) ++fgPixels[r.label[i]];
        if (strokes[i] == kBackground) ++bgPixels[r.label[i]];
    }
    std::vector<int> fixed(r.count(), kNone);  // a region painted both ways goes with the majority
    for (int i = 0; i < r.count(); ++i)
        if (fgPixels[i] || bgPixels[i])
            fixed[i] = fgPixels[i] >= bgPixels[i] ? kForeground : kBackground;
    for (const int side : {kForeground, kBackground})
        if (std::find(fixed.begin(), fixed.end(), side) == fixed.end())
            throw InputError(std::string("the ") +
                             (side == kForeground ? "foreground" : "background") +
                             " strokes only touch regions painted more the other way");
    const cv::Mat fgColours = sideColours(r, fixed, kForeground, s.options.colourClusters);
    const cv::Mat bgColours = sideColours(r, fixed, kBackground, s.options.colourClusters);
    MaxFlow graph(r.count());
    for (int i = 0; i < r.count(); ++i) {
        if (fixed[i] != kNone) {
            const bool fg = fixed[i] == kForeground;
            graph.addTerminals(i, fg ? kHard : 0.0, fg ? 0.0 : kHard);
            continue;
        }
        const double dF = nearest(fgColours, r.mean[i]), dB = nearest(bgColours, r.mean[i]);
        const double sum = dF + dB;
        const double costFg = sum > 0 ? dF / sum : 0.5;  // of calling the region foreground
        graph.addTerminals(i, (1.0 - costFg) * r.size[i], costFg * r.size[i]);
    }
    for (const auto& b : r.borders)
        graph.addEdge(b.a, b.b, s.options.smoothness * b.length * std::exp(-s.beta * b.colour2));
    graph.solve();

    Mask result(w, h);
    for (std::size_t i = 0; i < result.values.size(); ++i)
        result.values[i] = graph.sourceSide(r.label[i]) ? 255 : 0;
    s.strokes.swap(strokes);
    s.result = std::move(result);
    return s.result;
}

Mask lazySnap(const Image& image, const Mask& foreground, const Mask& background,
              const LazySnappingOptions& options) {
    LazySnapping tool(image, options);
    return tool.update(foreground, background);
}

}  // namespace tfs
