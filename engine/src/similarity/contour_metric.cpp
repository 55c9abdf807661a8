// contour and contour-paper: both compare the source's Canny edge pixels inside its mask with a
// tolerance-widened target edge map; they differ in how the target map is widened and tested.
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tfs/similarity/grey.h"
#include "tfs/similarity/metrics.h"

namespace tfs {
namespace {

cv::Mat view(GreyImage& grey) { return {grey.height, grey.width, CV_8UC1, grey.values.data()}; }

// Dilated variant: any target edge pixel within the window. Paper variant: the Gaussian-blurred
// target edge map K, 8-bit as in the paper.
void widen(GreyImage& edges, int window, ContourVariant variant) {
    if (window <= 1) return;
    cv::Mat m = view(edges);
    if (variant == ContourVariant::Dilated) {
        cv::dilate(m, m, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(window, window)));
    } else {
        // sigma 0: OpenCV's default for the size (its fixed 1-2-1 / 1-4-6-4-1 kernels up to 7x7).
        cv::GaussianBlur(m, m, cv::Size(window, window), 0.0, 0.0, cv::BORDER_REFLECT_101);
    }
}

// How a map was widened; a source and a target must agree (two contour metrics with other
// variants or windows share the prepared types).
struct Widening {
    ContourVariant variant;
    int window;
    bool operator==(const Widening&) const = default;
};

class ContourSource final : public PreparedSource {
  public:
    ContourSource(int w, int h, std::size_t maskPixels, Widening widening,
                  std::vector<std::int32_t> edges, std::vector<std::uint8_t> blurredAtEdges)
        : PreparedSource(w, h, maskPixels, edges.size(),
                         edges.empty() ? "source image has no edges inside its mask" : ""),
          widening(widening),
          edges_(std::move(edges)),
          blurredAtEdges_(std::move(blurredAtEdges)) {}

    const Widening widening;
    const std::vector<std::int32_t>& edges() const { return edges_; }
    /// K' at each edge pixel (paper variant only).
    const std::vector<std::uint8_t>& blurredAtEdges() const { return blurredAtEdges_; }

  private:
    std::vector<std::int32_t> edges_;
    std::vector<std::uint8_t> blurredAtEdges_;
};

class ContourTarget final : public PreparedTarget {
  public:
    ContourTarget(const Image& image, const MetricOptions& options, ContourVariant variant)
        : PreparedTarget(image.width, image.height),
          widening_{variant, windowFor(options, image.width, image.height)},
          widened_(cannyEdges(toGrey(image), options.cannyLow, options.cannyHigh)) {
        widen(widened_, widening_.window, variant);
    }
    const Widening& widening() const { return widening_; }
    const std::vector<std::uint8_t>& widened() const { return widened_.values; }

  private:
    Widening widening_;
    GreyImage widened_;
};

class ContourMetric final : public SimilarityMetric {
  public:
    ContourMetric(const MetricOptions& options, ContourVariant variant)
        : options_(options), variant_(variant) {}

    std::string name() const override {
        return variant_ == ContourVariant::Dilated ? "contour" : "contour-paper";
    }

  protected:
    std::unique_ptr<PreparedSource> doPrepareSource(const Image& image,
                                                    const Mask* mask) const override {
        GreyImage edges = cannyEdges(toGrey(image), options_.cannyLow, options_.cannyHigh);
        std::vector<std::int32_t> indices = edgeIndices(edges, mask);
        const Widening widening{variant_, windowFor(options_, image.width, image.height)};
        std::vector<std::uint8_t> blurred;
        if (variant_ == ContourVariant::Paper) {
            widen(edges, widening.window, variant_);
            blurred.reserve(indices.size());
            for (const std::int32_t i : indices) blurred.push_back(edges.values[i]);
        }
        const std::size_t maskPixels =
            mask != nullptr ? mask->count() : static_cast<std::size_t>(image.width) * image.height;
        return std::make_unique<ContourSource>(image.width, image.height, maskPixels, widening,
                                               std::move(indices), std::move(blurred));
    }

    std::unique_ptr<PreparedTarget> doPrepareTarget(const Image& image) const override {
        return std::make_unique<ContourTarget>(image, options_, variant_);
    }

    double doScore(const PreparedSource& preparedSource,
                   const PreparedTarget& preparedTarget) const override {
        const auto& source = ownPrepared<ContourSource>(preparedSource);
        const auto& target = ownPrepared<ContourTarget>(preparedTarget);
        const Widening own{variant_, windowFor(options_, source.width(), source.height())};
        if (!(source.widening == own && target.widening() == own))
            throw Error(name() + ": image was prepared by a contour metric with other options");
        const std::vector<std::uint8_t>& map = target.widened();
        const std::vector<std::int32_t>& edges = source.edges();
        std::size_t matched = 0;
        if (variant_ == ContourVariant::Dilated) {
            for (const std::int32_t i : edges) matched += map[i] != 0 ? 1 : 0;
        } else {
            const std::vector<std::uint8_t>& sourceK = source.blurredAtEdges();
            for (std::size_t k = 0; k < edges.size(); ++k) {
                const int difference = std::abs(int{map[edges[k]]} - int{sourceK[k]});
                matched += difference < options_.threshold ? 1 : 0;
            }
        }
        return static_cast<double>(matched) / static_cast<double>(edges.size());
    }

  private:
    MetricOptions options_;
    ContourVariant variant_;
};

}  // namespace

std::unique_ptr<SimilarityMetric> makeContourMetric(const MetricOptions& options,
                                                    ContourVariant variant) {
    validateOptions(options);
    return std::make_unique<ContourMetric>(options, variant);
}

}  // namespace tfs
