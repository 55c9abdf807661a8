#pragma once
// The image-similarity interface (paper section 5): how close a rendered target image is to an
// edited source image, in [0, 1]. The optimizer scores thousands of targets against a few fixed
// sources, so each side is prepared once: prepareSource() per source, prepareTarget() per target
// (shareable by every source of the same size), then score() is a cheap pass over the two.
// The variants live in metrics.h and are chosen by name through makeMetric().
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tfs/core/error.h"
#include "tfs/core/image.h"

namespace tfs {

using Rgb8 = std::array<std::uint8_t, 3>;

struct MetricOptions {
    /// contour-paper: a source edge pixel matches when |K - K'| < threshold (8-bit blurred edges).
    double threshold = 80.0;
    /// Tolerance window (dilation for contour, Gaussian for contour-paper, smoothing for hybrid):
    /// 0 = toleranceWindow(width, height); otherwise an odd size >= 1.
    int windowOverride = 0;
    double cannyLow = 50.0;
    double cannyHigh = 150.0;
    /// hybrid: weight of the contour term; the intensity term gets 1 - edgeWeight.
    double edgeWeight = 0.5;
    /// edge: the render background, what the appearance term measures a source's contrast
    /// against (a blank image scores 0).
    Rgb8 background{0, 0, 0};
};

/// Throws InputError naming the bad field (threshold outside (0, 255], even or negative window,
/// Canny thresholds not 0 <= low <= high, edgeWeight outside [0, 1]).
void validateOptions(const MetricOptions& options);

/// The paper's window, 3x3 at 256 px and 5x5 at 512, scaled so that its radius grows linearly
/// with the image: radius = max(1, round(min(width, height) / 256)), size = 2 * radius + 1.
/// 128 -> 3, 256 -> 3, 384 -> 5, 512 -> 5, 1024 -> 9.
int toleranceWindow(int width, int height);

/// The window a metric uses for a width x height image under `options`.
int windowFor(const MetricOptions& options, int width, int height);

/// Throws InputError when the image is empty, the mask's size differs from the image's, or the
/// mask selects nothing. A null mask means the whole image.
void checkSourceInputs(const Image& image, const Mask* mask);

/// A source image made ready for scoring. Every metric records the source's Canny edge pixels
/// inside its mask, so callers can report an edge-free source whatever the metric.
class PreparedSource {
  public:
    virtual ~PreparedSource() = default;
    PreparedSource(const PreparedSource&) = delete;
    PreparedSource& operator=(const PreparedSource&) = delete;

    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] std::size_t maskPixels() const { return maskPixels_; }
    [[nodiscard]] std::size_t edgePixels() const { return edgePixels_; }
    /// Why score() refuses this source (e.g. "source image has no edges inside its mask" for the
    /// contour metrics); empty when it can be scored.
    [[nodiscard]] const std::string& problem() const { return problem_; }
    [[nodiscard]] bool scorable() const { return problem_.empty(); }

  protected:
    PreparedSource(int width, int height, std::size_t maskPixels, std::size_t edgePixels,
                   std::string problem);

  private:
    int width_;
    int height_;
    std::size_t maskPixels_;
    std::size_t edgePixels_;
    std::string problem_;
};

/// A target image made ready for scoring against any source of its size.
class PreparedTarget {
  public:
    virtual ~PreparedTarget() = default;
    PreparedTarget(const PreparedTarget&) = delete;
    PreparedTarget& operator=(const PreparedTarget&) = delete;

    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }

  protected:
    PreparedTarget(int width, int height) : width_(width), height_(height) {}

  private:
    int width_;
    int height_;
};

/// A similarity metric. Immutable: every method is const and safe to call from many threads.
class SimilarityMetric {
  public:
    virtual ~SimilarityMetric() = default;

    [[nodiscard]] virtual std::string name() const = 0;

    /// Throws InputError (see checkSourceInputs). An edge-free source is NOT an error here: it is
    /// recorded (edgePixels() == 0, problem()) so the caller can report it.
    [[nodiscard]] std::unique_ptr<PreparedSource> prepareSource(const Image& image,
                                                                const Mask* mask) const;
    /// Throws InputError when the image is empty.
    [[nodiscard]] std::unique_ptr<PreparedTarget> prepareTarget(const Image& image) const;

    /// S in [0, 1], never NaN. Throws InputError when the source is not scorable (its problem())
    /// or the sizes differ; Error when either side was prepared by another metric.
    [[nodiscard]] double score(const PreparedSource& source, const PreparedTarget& target) const;

    /// One-shot prepare + score; throws what those throw.
    [[nodiscard]] double similarity(const Image& source, const Mask* mask,
                                    const Image& target) const;

  protected:
    virtual std::unique_ptr<PreparedSource> doPrepareSource(const Image& image,
                                                            const Mask* mask) const = 0;
    virtual std::unique_ptr<PreparedTarget> doPrepareTarget(const Image& image) const = 0;
    /// Called with a scorable source and a target of the same size.
    virtual double doScore(const PreparedSource& source, const PreparedTarget& target) const = 0;

    /// The concrete prepared type this metric made; throws Error when it is another metric's.
    template <class T, class Base>
    const T& ownPrepared(const Base& prepared) const {
        const T* own = dynamic_cast<const T*>(&prepared);
        if (own == nullptr) throw Error(name() + ": image was prepared by a different metric");
        return *own;
    }
};

/// The metric names makeMetric() knows, the default ("edge") first.
std::vector<std::string> metricNames();

/// Throws InputError for an unknown name (listing the known ones) or invalid options.
std::unique_ptr<SimilarityMetric> makeMetric(std::string_view name,
                                             const MetricOptions& options = {});

}  // namespace tfs
