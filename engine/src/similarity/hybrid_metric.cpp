// hybrid: the contour metric plus an intensity term, for fuzzy features whose edits move no
// Canny edges (the paper's failure case). The intensity term compares grey images smoothed over
// the same tolerance window, so it forgives the same small shifts the contour term does.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tfs/similarity/grey.h"
#include "tfs/similarity/metrics.h"

namespace tfs {
namespace {

cv::Mat smoothedGrey(const Image& image, int window) {
    GreyImage grey = toGrey(image);
    const cv::Mat in(grey.height, grey.width, CV_8UC1, grey.values.data());
    if (window <= 1) return in.clone();
    cv::Mat out;
    cv::GaussianBlur(in, out, cv::Size(window, window), 0.0, 0.0, cv::BORDER_REFLECT_101);
    return out;
}

class HybridSource final : public PreparedSource {
  public:
    HybridSource(std::unique_ptr<PreparedSource> contour, cv::Mat smoothed, cv::Mat mask)
        : PreparedSource(contour->width(), contour->height(), contour->maskPixels(),
                         contour->edgePixels(), ""),
          contour(std::move(contour)),
          smoothed(std::move(smoothed)),
          mask(std::move(mask)) {}
    std::unique_ptr<PreparedSource> contour;
    cv::Mat smoothed;
    cv::Mat mask;  ///< empty = the whole image
};

class HybridTarget final : public PreparedTarget {
  public:
    HybridTarget(std::unique_ptr<PreparedTarget> contour, cv::Mat smoothed)
        : PreparedTarget(contour->width(), contour->height()),
          contour(std::move(contour)),
          smoothed(std::move(smoothed)) {}
    const std::unique_ptr<PreparedTarget> contour;
    const cv::Mat smoothed;
};

class HybridMetric final : public SimilarityMetric {
  public:
    explicit HybridMetric(const MetricOptions& options)
        : options_(options), contour_(makeContourMetric(options, ContourVariant::Dilated)) {}
    std::string name() const override { return "hybrid"; }

  protected:
    std::unique_ptr<PreparedSource> doPrepareSource(const Image& image,
                                                    const Mask* mask) const override {
        cv::Mat maskMat;
        if (mask != nullptr)
            cv::Mat(mask->height, mask->width, CV_8UC1,
                    const_cast<std::uint8_t*>(mask->values.data()))
                .copyTo(maskMat);
        return std::make_unique<HybridSource>(contour_->prepareSource(image, mask),
                                              smoothedGrey(image, window(image)), maskMat);
    }

    std::unique_ptr<PreparedTarget> doPrepareTarget(const Image& image) const override {
        return std::make_unique<HybridTarget>(contour_->prepareTarget(image),
                                              smoothedGrey(image, window(image)));
    }

    double doScore(const PreparedSource& preparedSource,
                   const PreparedTarget& preparedTarget) const override {
        const auto& source = ownPrepared<HybridSource>(preparedSource);
        const auto& target = ownPrepared<HybridTarget>(preparedTarget);
        const double absSum =
            source.mask.empty()
                ? cv::norm(source.smoothed, target.smoothed, cv::NORM_L1)
                : cv::norm(source.smoothed, target.smoothed, cv::NORM_L1, source.mask);
        const double intensity = 1.0 - absSum / (255.0 * static_cast<double>(source.maskPixels()));
        // An edge-free source has no contour to match: the intensity term alone decides.
        if (!source.contour->scorable()) return intensity;
        const double contour = contour_->score(*source.contour, *target.contour);
        return options_.edgeWeight * contour + (1.0 - options_.edgeWeight) * intensity;
    }

  private:
    int window(const Image& image) const { return windowFor(options_, image.width, image.height); }

    MetricOptions options_;
    std::unique_ptr<SimilarityMetric> contour_;
};

}  // namespace

std::unique_ptr<SimilarityMetric> makeHybridMetric(const MetricOptions& options) {
    validateOptions(options);
    return std::make_unique<HybridMetric>(options);
}

}  // namespace tfs
