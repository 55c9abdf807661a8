#include "tfs/selection/lazy_snapping.h"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "cv_bridge.h"
#include "tfs/core/error.h"

namespace tfs {

using namespace selection_detail;

namespace {

constexpr int kGmmComponents = 5;  // GrabCut's, fixed in OpenCV
constexpr int kMaxClusterSamples = 4000;
constexpr int kModelSide = 128;

/// k-means centres (BGR, float) of the image's colours under the label `which`.
cv::Mat strokeColours(const cv::Mat& bgr, const cv::Mat& labels, int which, int clusters) {
    std::vector<cv::Vec3f> samples;
    for (int y = 0; y < bgr.rows; ++y)
        for (int x = 0; x < bgr.cols; ++x)
            if (labels.at<std::uint8_t>(y, x) == which)
                samples.emplace_back(bgr.at<cv::Vec3b>(y, x));
    // A regular subsample keeps k-means cheap on long strokes.
    if (samples.size() > kMaxClusterSamples) {
        const std::size_t stride = samples.size() / kMaxClusterSamples + 1;
        std::vector<cv::Vec3f> kept;
        for (std::size_t i = 0; i < samples.size(); i += stride) kept.push_back(samples[i]);
        samples.swap(kept);
    }
    const int k = std::min<int>(clusters, static_cast<int>(samples.size()));
    cv::Mat data(static_cast<int>(samples.size()), 3, CV_32F, samples.data());
    cv::Mat assignment, centres;
    cv::kmeans(data, k, assignment,
               cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 10, 1.0), 1,
               cv::KMEANS_PP_CENTERS, centres);
    return centres;
}

float nearest(const cv::Mat& centres, const cv::Vec3b& c) {
    float best = std::numeric_limits<float>::max();
    for (int i = 0; i < centres.rows; ++i) {
        const float* m = centres.ptr<float>(i);
        const float d0 = c[0] - m[0], d1 = c[1] - m[1], d2 = c[2] - m[2];
        best = std::min(best, d0 * d0 + d1 * d1 + d2 * d2);
    }
    return best;
}

/// Unpainted pixels start as probable foreground where their colour is nearer the foreground
/// strokes' colours (Li et al.'s likelihood energy E1), else probable background.
void initialLabels(const cv::Mat& bgr, cv::Mat& labels, int clusters) {
    const cv::Mat fg = strokeColours(bgr, labels, cv::GC_FGD, clusters);
    const cv::Mat bg = strokeColours(bgr, labels, cv::GC_BGD, clusters);
    for (int y = 0; y < bgr.rows; ++y)
        for (int x = 0; x < bgr.cols; ++x) {
            auto& l = labels.at<std::uint8_t>(y, x);
            if (l == cv::GC_FGD || l == cv::GC_BGD) continue;
            const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
            l = nearest(fg, c) < nearest(bg, c) ? cv::GC_PR_FGD : cv::GC_PR_BGD;
        }
}

/// GrabCut's GMMs, first fitted by k-means over every pixel of each side: on a copy at most
/// kModelSide px across, because that k-means is most of a first update's cost (about 300 ms at
/// 512 px) and colour models do not depend on resolution.
void initialModels(const cv::Mat& bgr, const cv::Mat& labels, cv::Mat& bgdModel,
                   cv::Mat& fgdModel) {
    const double scale = std::min(1.0, double(kModelSide) / std::max(bgr.cols, bgr.rows));
    cv::Mat small = bgr, smallLabels = labels.clone();
    if (scale < 1.0) {
        cv::resize(bgr, small, cv::Size(), scale, scale, cv::INTER_AREA);
        cv::resize(labels, smallLabels, small.size(), 0, 0, cv::INTER_NEAREST);
    }
    const int fgSide = cv::countNonZero(smallLabels == cv::GC_FGD) +
                       cv::countNonZero(smallLabels == cv::GC_PR_FGD);
    if (fgSide < kGmmComponents || int(smallLabels.total()) - fgSide < kGmmComponents) {
        small = bgr;  // thin strokes vanished in the copy
        smallLabels = labels.clone();
    }
    cv::grabCut(small, smallLabels, cv::Rect(), bgdModel, fgdModel, 1, cv::GC_INIT_WITH_MASK);
}

}  // namespace

struct LazySnapping::Impl {
    LazySnappingOptions options;
    cv::Mat bgr;
    cv::Mat labels;  // GC_BGD, GC_FGD (strokes), GC_PR_BGD, GC_PR_FGD (the cut)
    cv::Mat bgdModel, fgdModel;
    bool started = false;
    Mask result;
};

LazySnapping::LazySnapping(const Image& image, const LazySnappingOptions& options)
    : impl_(std::make_unique<Impl>()) {
    if (image.empty()) throw InputError("lazy snapping needs a non-empty image");
    if (options.initialIterations < 1 || options.updateIterations < 1 || options.colourClusters < 1)
        throw InputError("lazy snapping: iterations and colour clusters must be at least 1");
    impl_->options = options;
    impl_->bgr = toBgr(image);
    reset();
}

LazySnapping::~LazySnapping() = default;
LazySnapping::LazySnapping(LazySnapping&&) noexcept = default;
LazySnapping& LazySnapping::operator=(LazySnapping&&) noexcept = default;

void LazySnapping::reset() {
    impl_->labels = cv::Mat(impl_->bgr.size(), CV_8UC1, cv::Scalar(cv::GC_PR_BGD));
    impl_->bgdModel.release();
    impl_->fgdModel.release();
    impl_->started = false;
    impl_->result = Mask();
}

const Mask& LazySnapping::mask() const { return impl_->result; }

const Mask& LazySnapping::update(const Mask& foreground, const Mask& background) {
    Impl& s = *impl_;
    const int w = s.bgr.cols, h = s.bgr.rows;
    if (!foreground.empty()) requireSize(foreground, w, h, "foreground stroke mask");
    if (!background.empty()) requireSize(background, w, h, "background stroke mask");
    cv::Mat labels = s.labels.clone();
    if (!background.empty()) labels.setTo(cv::GC_BGD, view(background));
    if (!foreground.empty()) labels.setTo(cv::GC_FGD, view(foreground));
    const int fgPainted = cv::countNonZero(labels == cv::GC_FGD);
    const int bgPainted = cv::countNonZero(labels == cv::GC_BGD);
    if (fgPainted == 0) throw InputError("no foreground strokes: paint inside the feature");
    if (bgPainted == 0) throw InputError("no background strokes: paint outside the feature");

    // GrabCut's deterministic only with its k-means seeded; theRNG() is per thread.
    cv::theRNG().state = 0x5eed;
    try {
        // Unpainted pixels are relabelled from the strokes' colours on every update, so the cut
        // answers the strokes (as in Li et al.) instead of reinforcing its previous guess.
        initialLabels(s.bgr, labels, s.options.colourClusters);
        if (!s.started) {
            // GrabCut fits 5-component GMMs to each side: each needs that many pixels.
            const int fgSide =
                cv::countNonZero(labels == cv::GC_FGD) + cv::countNonZero(labels == cv::GC_PR_FGD);
            if (fgSide < kGmmComponents || w * h - fgSide < kGmmComponents)
                throw InputError("strokes cover too few pixels (each side needs " +
                                 std::to_string(kGmmComponents) + ")");
            initialModels(s.bgr, labels, s.bgdModel, s.fgdModel);
            cv::grabCut(s.bgr, labels, cv::Rect(), s.bgdModel, s.fgdModel,
                        s.options.initialIterations, cv::GC_EVAL);
        } else {
            // The kept GMMs seed the component assignment; one iteration re-learns them.
            cv::grabCut(s.bgr, labels, cv::Rect(), s.bgdModel, s.fgdModel,
                        s.options.updateIterations, cv::GC_EVAL);
        }
    } catch (const cv::Exception& e) {
        throw Error(std::string("lazy snapping: ") + e.what());
    }
    s.labels = labels;
    s.started = true;
    cv::Mat selected = (labels == cv::GC_FGD) | (labels == cv::GC_PR_FGD);
    s.result = toMask(selected);
    return s.result;
}

Mask lazySnap(const Image& image, const Mask& foreground, const Mask& background,
              const LazySnappingOptions& options) {
    LazySnapping tool(image, options);
    return tool.update(foreground, background);
}

}  // namespace tfs
