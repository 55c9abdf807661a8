// Mean SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) on the grey images, over the source's mask.
// Each side's local means of x and x^2 are precomputed; a score blurs only the x*y product.
#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "tfs/similarity/grey.h"
#include "tfs/similarity/metrics.h"

namespace tfs {
namespace {

constexpr float kC1 = (0.01f * 255) * (0.01f * 255);
constexpr float kC2 = (0.03f * 255) * (0.03f * 255);
constexpr double kSigma = 1.5;
// Grey values are stored offset by -128. Variances and covariances are formed as
// E[x^2] - E[x]^2 in float in the scoring loop; the offset (which they do not see) keeps that
// difference small, so constant images score their analytic SSIM to ~1e-5 (float).
constexpr float kOffset = 128.0f;

// 11x11 as in the paper, shrunk (odd) for images smaller than that.
int ssimWindow(int width, int height) {
    const int side = std::min({11, width, height});
    return side % 2 == 1 ? side : side - 1;
}

void blur(const cv::Mat& m, cv::Mat& out) {
    const int window = ssimWindow(m.cols, m.rows);
    cv::GaussianBlur(m, out, cv::Size(window, window), kSigma, kSigma, cv::BORDER_REFLECT_101);
}

void product(const cv::Mat& a, const cv::Mat& b, cv::Mat& out) {
    out.create(a.size(), CV_32F);
    const float* pa = a.ptr<float>();
    const float* pb = b.ptr<float>();
    float* po = out.ptr<float>();
    const std::size_t n = a.total();
    for (std::size_t i = 0; i < n; ++i) po[i] = pa[i] * pb[i];
}

// The offset grey image and its local means of x and x^2.
struct Moments {
    cv::Mat value, mean, meanOfSquares;
};

Moments momentsOf(const GreyImage& grey) {
    Moments m;
    cv::Mat(grey.height, grey.width, CV_8UC1, const_cast<std::uint8_t*>(grey.values.data()))
        .convertTo(m.value, CV_32F, 1.0, -kOffset);
    blur(m.value, m.mean);
    cv::Mat squares;
    product(m.value, m.value, squares);
    blur(squares, m.meanOfSquares);
    return m;
}

class SsimSource final : public PreparedSource {
  public:
    SsimSource(int w, int h, std::size_t maskPixels, std::size_t edgePixels, Moments moments,
               std::vector<std::uint8_t> mask)
        : PreparedSource(w, h, maskPixels, edgePixels, ""),
          moments(std::move(moments)),
          mask(std::move(mask)) {}
    const Moments moments;
    const std::vector<std::uint8_t> mask;  ///< empty = the whole image
};

class SsimTarget final : public PreparedTarget {
  public:
    explicit SsimTarget(const Image& image)
        : PreparedTarget(image.width, image.height), moments(momentsOf(toGrey(image))) {}
    const Moments moments;
};

class SsimMetric final : public SimilarityMetric {
  public:
    explicit SsimMetric(const MetricOptions& options) : options_(options) {}
    std::string name() const override { return "ssim"; }

  protected:
    std::unique_ptr<PreparedSource> doPrepareSource(const Image& image,
                                                    const Mask* mask) const override {
        const GreyImage grey = toGrey(image);
        const std::size_t edgePixels =
            edgeIndices(cannyEdges(grey, options_.cannyLow, options_.cannyHigh), mask).size();
        const std::size_t maskPixels =
            mask != nullptr ? mask->count() : static_cast<std::size_t>(image.width) * image.height;
        return std::make_unique<SsimSource>(
            image.width, image.height, maskPixels, edgePixels, momentsOf(grey),
            mask != nullptr ? mask->values : std::vector<std::uint8_t>{});
    }

    std::unique_ptr<PreparedTarget> doPrepareTarget(const Image& image) const override {
        return std::make_unique<SsimTarget>(image);
    }

    double doScore(const PreparedSource& preparedSource,
                   const PreparedTarget& preparedTarget) const override {
        const auto& source = ownPrepared<SsimSource>(preparedSource);
        const Moments& x = source.moments;
        const Moments& y = ownPrepared<SsimTarget>(preparedTarget).moments;
        cv::Mat products, meanOfProducts;
        product(x.value, y.value, products);
        blur(products, meanOfProducts);
        // Row by row into a float buffer (a tight loop the compiler vectorizes), then the masked
        // sum in double.
        const int cols = x.value.cols;
        std::vector<float> row(static_cast<std::size_t>(cols));
        const std::uint8_t* mask = source.mask.empty() ? nullptr : source.mask.data();
        double sum = 0.0;
        for (int r = 0; r < x.value.rows; ++r) {
            const float* mx = x.mean.ptr<float>(r);
            const float* my = y.mean.ptr<float>(r);
            const float* sx = x.meanOfSquares.ptr<float>(r);
            const float* sy = y.meanOfSquares.ptr<float>(r);
            const float* sxy = meanOfProducts.ptr<float>(r);
            for (int c = 0; c < cols; ++c) {
                const float covariance = sxy[c] - mx[c] * my[c];
                const float variances = (sx[c] - mx[c] * mx[c]) + (sy[c] - my[c] * my[c]);
                const float a = mx[c] + kOffset, b = my[c] + kOffset;
                row[c] = (2 * a * b + kC1) * (2 * covariance + kC2) /
                         ((a * a + b * b + kC1) * (variances + kC2));
            }
            const std::uint8_t* m =
                mask != nullptr ? mask + static_cast<std::size_t>(r) * cols : nullptr;
            for (int c = 0; c < cols; ++c) {
                if (m == nullptr || m[c] != 0) sum += row[c];
            }
        }
        const double count = static_cast<double>(source.maskPixels());
        return std::clamp(sum / count, 0.0, 1.0);
    }

  private:
    MetricOptions options_;
};

}  // namespace

std::unique_ptr<SimilarityMetric> makeSsimMetric(const MetricOptions& options) {
    validateOptions(options);
    return std::make_unique<SsimMetric>(options);
}

}  // namespace tfs
