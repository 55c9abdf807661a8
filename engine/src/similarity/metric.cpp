#include "tfs/similarity/metric.h"

#include <algorithm>
#include <cmath>

#include "tfs/similarity/metrics.h"

namespace tfs {
namespace {

std::string sizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

void validateOptions(const MetricOptions& options) {
    if (!(options.threshold > 0.0 && options.threshold <= 255.0))
        throw InputError("similarity threshold must lie in (0, 255], got " +
                         std::to_string(options.threshold));
    if (options.windowOverride < 0 ||
        (options.windowOverride != 0 && options.windowOverride % 2 == 0))
        throw InputError("similarity window must be 0 (automatic) or an odd size >= 1, got " +
                         std::to_string(options.windowOverride));
    if (!(options.cannyLow >= 0.0 && options.cannyLow <= options.cannyHigh))
        throw InputError("Canny thresholds must satisfy 0 <= low <= high");
    if (!(options.edgeWeight >= 0.0 && options.edgeWeight <= 1.0))
        throw InputError("hybrid edge weight must lie in [0, 1], got " +
                         std::to_string(options.edgeWeight));
}

int toleranceWindow(int width, int height) {
    const int side = std::min(width, height);
    const int radius = std::max(1, static_cast<int>(std::lround(side / 256.0)));
    return 2 * radius + 1;
}

int windowFor(const MetricOptions& options, int width, int height) {
    return options.windowOverride != 0 ? options.windowOverride : toleranceWindow(width, height);
}

void checkSourceInputs(const Image& image, const Mask* mask) {
    if (image.empty()) throw InputError("source image is empty");
    if (mask == nullptr) return;
    if (mask->width != image.width || mask->height != image.height)
        throw InputError("mask is " + sizeText(mask->width, mask->height) + " but its image is " +
                         sizeText(image.width, image.height));
    if (mask->count() == 0) throw InputError("mask selects no pixels");
}

PreparedSource::PreparedSource(int width, int height, std::size_t maskPixels,
                               std::size_t edgePixels, std::string problem)
    : width_(width),
      height_(height),
      maskPixels_(maskPixels),
      edgePixels_(edgePixels),
      problem_(std::move(problem)) {}

std::unique_ptr<PreparedSource> SimilarityMetric::prepareSource(const Image& image,
                                                                const Mask* mask) const {
    checkSourceInputs(image, mask);
    return doPrepareSource(image, mask);
}

std::unique_ptr<PreparedTarget> SimilarityMetric::prepareTarget(const Image& image) const {
    if (image.empty()) throw InputError("target image is empty");
    return doPrepareTarget(image);
}

double SimilarityMetric::score(const PreparedSource& source, const PreparedTarget& target) const {
    if (!source.scorable()) throw InputError(name() + ": " + source.problem());
    if (source.width() != target.width() || source.height() != target.height())
        throw InputError(name() + ": target is " + sizeText(target.width(), target.height()) +
                         " but the source is " + sizeText(source.width(), source.height()));
    return doScore(source, target);
}

double SimilarityMetric::similarity(const Image& source, const Mask* mask,
                                    const Image& target) const {
    const auto preparedSource = prepareSource(source, mask);
    const auto preparedTarget = prepareTarget(target);
    return score(*preparedSource, *preparedTarget);
}

std::vector<std::string> metricNames() {
    return {"edge", "contour", "contour-paper", "ssim", "hybrid"};
}

std::unique_ptr<SimilarityMetric> makeMetric(std::string_view name, const MetricOptions& options) {
    if (name == "edge") return makeEdgeMetric(options);
    if (name == "contour") return makeContourMetric(options, ContourVariant::Dilated);
    if (name == "contour-paper") return makeContourMetric(options, ContourVariant::Paper);
    if (name == "ssim") return makeSsimMetric(options);
    if (name == "hybrid") return makeHybridMetric(options);
    std::string known;
    for (const auto& n : metricNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown similarity metric '" + std::string(name) + "' (known: " + known +
                     ")");
}

}  // namespace tfs
