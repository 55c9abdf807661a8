// edge: the contour comparison made to rank images the way users do (issue 11). Three changes
// to `contour`, each measured on the validity suite (docs/metric-check.md):
// - edge strength, not edge presence: a source edge pixel earns the target's strongest grey
//   gradient within the tolerance window relative to its own (capped at 1), so an edge seen
//   through a translucent layer counts in proportion to its contrast, and S moves smoothly with
//   opacity instead of jumping when Canny's thresholds are crossed. Where the source has
//   contours is still Canny's call.
// - chance correction: `contour` is recall only, so any image dense with edges (noise, a bone
//   image full of texture) matches most source edges by chance (noise scored 0.99). The chance
//   level is measured, not assumed: the same source edges displaced by a fixed offset in eight
//   directions, scored against the same target. S = (raw - chance) / (1 - chance), Cohen's
//   kappa, so the source itself and any image holding its contours and more score 1, noise and
//   blank images 0.
// - an appearance term for sources with few contours (the paper's failure case, a fuzzy feature):
//   the mean grey difference inside the mask relative to the source's own contrast against the
//   background, weighted by how much contour the source lacks.
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "tfs/similarity/grey.h"
#include "tfs/similarity/metrics.h"

namespace tfs {
namespace {

// Tolerance (the paper's 3 x 3 window at 256 px) and chance offset; lengths scale with the image.
constexpr double kWindowRadius = 1.0;
constexpr double kChanceOffset = 12.0;

double scaleOf(int width, int height) { return std::max(1.0, std::min(width, height) / 256.0); }

cv::Mat greyMat(const Image& image) {
    GreyImage grey = toGrey(image);
    return cv::Mat(grey.height, grey.width, CV_8UC1, grey.values.data()).clone();
}

// Grey smoothed over the tolerance scale, as float: the appearance term forgives the shifts the
// edge term forgives.
cv::Mat smoothedGrey(const cv::Mat& grey, double scale) {
    cv::Mat f;
    grey.convertTo(f, CV_32F);
    const int size = 2 * static_cast<int>(std::lround(2.0 * scale)) + 1;
    cv::GaussianBlur(f, f, cv::Size(size, size), scale, scale, cv::BORDER_REFLECT_101);
    return f;
}

// Grey gradient magnitude (Sobel of the smoothed grey, per pixel).
cv::Mat gradientMagnitude(const cv::Mat& smoothed) {
    cv::Mat gx, gy, magnitude;
    cv::Sobel(smoothed, gx, CV_32F, 1, 0, 3, 0.125, 0.0, cv::BORDER_REPLICATE);
    cv::Sobel(smoothed, gy, CV_32F, 0, 1, 3, 0.125, 0.0, cv::BORDER_REPLICATE);
    cv::magnitude(gx, gy, magnitude);
    return magnitude;
}

// The strongest gradient within `radius` windows of every pixel. A source edge's strength is its
// own over the window; a target is searched over twice the radius, so a contour shifted by up to
// the window radius still finds its full strength.
cv::Mat windowMaximum(const cv::Mat& magnitude, double scale, int radiusFactor) {
    const int size = 2 * radiusFactor * static_cast<int>(std::lround(kWindowRadius * scale)) + 1;
    cv::Mat out;
    cv::dilate(magnitude, out, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(size, size)));
    return out;
}

struct EdgePoint {
    int x, y;
    float strength;  ///< the source's gradient magnitude there
};

// The credit of a target gradient against a source edge's: their ratio, capped at 1. The 1
// grey level per pixel added to both keeps a faint edge from being matched by nothing and an
// identical image at exactly 1.
// `denominator` is the source's strength + 1.
inline float credit(float target, float denominator) {
    return std::min(1.0f, (target + 1.0f) / denominator);
}

// The source's edge points displaced by one offset, those still on the image: where they land
// in the target's (continuous) maxima and their credit's denominator, strength + 1.
struct ShiftedPoints {
    std::vector<std::uint32_t> index;
    std::vector<float> denominator;
};

ShiftedPoints shift(const std::vector<EdgePoint>& points, int width, int height, int dx, int dy) {
    ShiftedPoints out;
    for (const EdgePoint& p : points) {
        const int x = p.x + dx, y = p.y + dy;
        if (x < 0 || y < 0 || x >= width || y >= height) continue;
        out.index.push_back(static_cast<std::uint32_t>(y * width + x));
        out.denominator.push_back(p.strength + 1.0f);
    }
    return out;
}

// The scored offsets: none first, then the eight chance offsets.
std::vector<ShiftedPoints> shiftAll(const std::vector<EdgePoint>& points, int width, int height,
                                    double scale) {
    const int d = static_cast<int>(std::lround(kChanceOffset * scale));
    const int offsets[9][2] = {{0, 0}, {d, 0},   {-d, 0}, {0, d}, {0, -d},
                               {d, d}, {-d, -d}, {d, -d}, {-d, d}};
    std::vector<ShiftedPoints> out;
    for (const auto& o : offsets) out.push_back(shift(points, width, height, o[0], o[1]));
    return out;
}

// Mean credit of displaced points against the target's window maxima. Four partial sums keep
// the divider busy where one sum waited on each addition; the order cannot change the result:
// credits are floats in [2^-8, 1] (a grey gradient here is at most 181), so any sum of up to
// 2^21 of them (1080p) is exact in double.
double meanCredit(const ShiftedPoints& points, const cv::Mat& maximum) {
    const float* m = maximum.ptr<float>();
    const std::uint32_t* index = points.index.data();
    const float* denominator = points.denominator.data();
    const std::size_t n = points.index.size();
    double sum[4] = {0, 0, 0, 0};
    std::size_t i = 0;
#if defined(__SSE2__)
    // Four credits a step, branch-free: whether a credit reaches the cap of 1 is as good as
    // random across candidates, and a mispredicted branch per credit cost more than the rest.
    // The lanes do credit()'s operations (the minimum agrees for every non-NaN ratio).
    __m128d lo = _mm_setzero_pd(), hi = _mm_setzero_pd();
    const __m128 one = _mm_set1_ps(1.0f);
    for (; i + 4 <= n; i += 4) {
        const __m128 t =
            _mm_setr_ps(m[index[i]], m[index[i + 1]], m[index[i + 2]], m[index[i + 3]]);
        const __m128 c =
            _mm_min_ps(_mm_div_ps(_mm_add_ps(t, one), _mm_loadu_ps(denominator + i)), one);
        lo = _mm_add_pd(lo, _mm_cvtps_pd(c));
        hi = _mm_add_pd(hi, _mm_cvtps_pd(_mm_movehl_ps(c, c)));
    }
    _mm_storeu_pd(sum, lo);
    _mm_storeu_pd(sum + 2, hi);
#else
    for (; i + 4 <= n; i += 4)
        for (int k = 0; k < 4; ++k) sum[k] += credit(m[index[i + k]], denominator[i + k]);
#endif
    for (; i < n; ++i) sum[0] += credit(m[index[i]], denominator[i]);
    return n > 0 ? ((sum[0] + sum[1]) + (sum[2] + sum[3])) / double(n) : 0.0;
}

double chanceCredit(const std::vector<ShiftedPoints>& shifted, const cv::Mat& maximum) {
    double sum = 0;
    for (std::size_t o = 1; o < shifted.size(); ++o) sum += meanCredit(shifted[o], maximum);
    return sum / 8.0;
}

class EdgeSource final : public PreparedSource {
  public:
    EdgeSource(int w, int h, std::size_t maskPixels, std::size_t points,
               std::vector<ShiftedPoints> shifted, double ownChance, double contourWeight,
               cv::Mat smoothed, cv::Mat mask, double contrast, std::string problem)
        : PreparedSource(w, h, maskPixels, points, std::move(problem)),
          shifted(std::move(shifted)),
          ownChance(ownChance),
          contourWeight(contourWeight),
          smoothed(std::move(smoothed)),
          mask(std::move(mask)),
          contrast(contrast) {}
    const std::vector<ShiftedPoints> shifted;  ///< per scored offset (shiftAll)
    const double ownChance;                    ///< chance credit of the source against itself
    const double contourWeight;  ///< the edge term's share; the appearance term gets the rest
    const cv::Mat smoothed;
    const cv::Mat mask;     ///< empty = the whole image
    const double contrast;  ///< mean |grey - background grey| inside the mask
};

class EdgeTarget final : public PreparedTarget {
  public:
    EdgeTarget(int w, int h, cv::Mat maximum, cv::Mat smoothed)
        : PreparedTarget(w, h), maximum(std::move(maximum)), smoothed(std::move(smoothed)) {}
    const cv::Mat maximum;  ///< windowMaximum of the gradient magnitude
    const cv::Mat smoothed;
};

class EdgeMetric final : public SimilarityMetric {
  public:
    explicit EdgeMetric(const MetricOptions& options) : options_(options) {}
    std::string name() const override { return "edge"; }

  protected:
    std::unique_ptr<PreparedSource> doPrepareSource(const Image& image,
                                                    const Mask* mask) const override {
        const double scale = scaleOf(image.width, image.height);
        const cv::Mat grey = greyMat(image);
        cv::Mat edges;
        cv::Canny(grey, edges, options_.cannyLow, options_.cannyHigh, 3, false);
        cv::Mat maskMat;
        if (mask != nullptr)
            cv::Mat(mask->height, mask->width, CV_8UC1,
                    const_cast<std::uint8_t*>(mask->values.data()))
                .copyTo(maskMat);
        cv::Mat smoothed = smoothedGrey(grey, scale);
        const cv::Mat magnitude = gradientMagnitude(smoothed);
        // A contour's strength is the strongest gradient across it (Canny puts the pixel on the
        // steepest point, smoothing spreads it).
        const cv::Mat strength = windowMaximum(magnitude, scale, 1);
        std::vector<EdgePoint> points;
        for (int y = 0; y < edges.rows; ++y)
            for (int x = 0; x < edges.cols; ++x)
                if (edges.at<std::uint8_t>(y, x) != 0 &&
                    (maskMat.empty() || maskMat.at<std::uint8_t>(y, x) != 0))
                    points.push_back({x, y, strength.at<float>(y, x)});
        const std::size_t maskPixels =
            mask != nullptr ? mask->count() : static_cast<std::size_t>(image.width) * image.height;
        std::vector<ShiftedPoints> shifted = shiftAll(points, image.width, image.height, scale);
        const double ownChance =
            points.empty() ? 0.0 : chanceCredit(shifted, windowMaximum(magnitude, scale, 2));
        // A closed contour around the whole mask is ~3.5 sqrt(area) long: a source with that much
        // contour is judged by it alone, one with none by its appearance alone.
        const double contourWeight =
            std::min(1.0, double(points.size()) / std::sqrt(double(maskPixels)));
        const Rgb8 bg = options_.background;
        const double bgGrey = 0.299 * bg[0] + 0.587 * bg[1] + 0.114 * bg[2];
        const double contrast =
            maskMat.empty()
                ? cv::norm(smoothed - bgGrey, cv::NORM_L1) / double(maskPixels)
                : cv::norm(smoothed - bgGrey, cv::NORM_L1, maskMat) / double(maskPixels);
        std::string problem;
        if (contourWeight < 1.0 && contrast < 1.0)
            problem = "source image is blank (the background) inside its mask";
        return std::make_unique<EdgeSource>(
            image.width, image.height, maskPixels, points.size(), std::move(shifted), ownChance,
            contourWeight, std::move(smoothed), std::move(maskMat), contrast, std::move(problem));
    }

    std::unique_ptr<PreparedTarget> doPrepareTarget(const Image& image) const override {
        const double scale = scaleOf(image.width, image.height);
        cv::Mat smoothed = smoothedGrey(greyMat(image), scale);
        cv::Mat maximum = windowMaximum(gradientMagnitude(smoothed), scale, 2);
        return std::make_unique<EdgeTarget>(image.width, image.height, std::move(maximum),
                                            std::move(smoothed));
    }

    double doScore(const PreparedSource& preparedSource,
                   const PreparedTarget& preparedTarget) const override {
        const auto& source = ownPrepared<EdgeSource>(preparedSource);
        const auto& target = ownPrepared<EdgeTarget>(preparedTarget);
        double contour = 0.0;
        if (source.contourWeight > 0.0) {
            const double raw = meanCredit(source.shifted[0], target.maximum);
            const double chance = chanceCredit(source.shifted, target.maximum);
            // Kappa: credit above chance over the room the target leaves above chance, so a
            // target holding the source's contours and more (a fused image) still scores 1. A
            // target dense with gradients everywhere leaves almost no room; that room is floored
            // (at a quarter, or the source's own room when it is denser) so noise scores ~0,
            // not 0 / 0, and the source itself exactly 1.
            const double floor = std::min(0.25, std::max(1.0 - source.ownChance, 1e-3));
            contour = std::clamp((raw - chance) / std::max(1.0 - chance, floor), 0.0, 1.0);
        }
        double appearance = 0.0;
        if (source.contourWeight < 1.0) {
            const double diff =
                source.mask.empty()
                    ? cv::norm(source.smoothed, target.smoothed, cv::NORM_L1)
                    : cv::norm(source.smoothed, target.smoothed, cv::NORM_L1, source.mask);
            appearance =
                std::clamp(1.0 - diff / double(source.maskPixels()) / source.contrast, 0.0, 1.0);
        }
        return source.contourWeight * contour + (1.0 - source.contourWeight) * appearance;
    }

  private:
    MetricOptions options_;
};

}  // namespace

std::unique_ptr<SimilarityMetric> makeEdgeMetric(const MetricOptions& options) {
    validateOptions(options);
    return std::make_unique<EdgeMetric>(options);
}

}  // namespace tfs
