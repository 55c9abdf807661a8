#pragma once
// Edits as energies (paper section 4). Every image term has the form c * |t - S|, S the
// similarity of the target image to one prepared source (an image with an optional mask):
//   fuse    (eq. 1)  c = t = V_k      (the vote)
//   blend   (eq. 2)  c = t = alpha_k
//   delete  (eq. 3)  region A: c = 1, t = 0 (gives S_A); region B: c = 1, t = 1 (gives 1 - S_B)
// and the mixed edit (eq. 4) is their sum. The timeline adds terms with c != t (targets mapped
// onto the reachable range).
//
// Image similarity alone cannot ask for two occluding materials at once: an image of the bone
// alone already matches a skin source's silhouette, so for votes 1/1 the bone scores better than
// any image showing both (measured, docs/metric-check.md). The visibility term adds what the
// votes mean in object space: each fuse or blend source should contribute at least its share of
// the votes (f_k = V_k / sum of the operation's votes) to what reaches the screen. Its presence
// P_k = (W_k - low_k) / (high_k - low_k), clamped to [0, 1], with W_k the composited opacity its
// TF classifies inside its region (visibility.h), high_k the same in its own source image and
// low_k in the other sources' images (so a source that already shows some of another's material
// is not credited for it); the term is weight * c * max(0, f_k - P_k) / f_k.
//
// A blend asks for something else: an image a of the way from one source to the other, on
// screen. How far along the object-space presence is says little about that (it saturates with
// opacity: a skull under skin at a quarter of the keyframe's opacity is already half-way in
// presence), so blends measure progress where users see it: the target projected onto the line
// from source A to source B in CIELAB, pixel by pixel, p = sum <T - A, B - A> / sum |B - A|^2
// over the sources' regions; the term is weight * |p - a_B / (a_A + a_B)|. The mean delta E the
// timeline judges evenness by is measured in the same space.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/render/visibility.h"
#include "tfs/similarity/metric.h"

namespace tfs {

/// An energy by name: an image metric (metricNames()), optionally "+visibility" (the object-space
/// and blend-progress terms above) and "+smooth" (a roughness prior on the TF: opacity that
/// oscillates more along the value axis than the sources together do costs). "edge+visibility"
/// is the default; a bare metric name is the paper's energy. The prior is not in the default:
/// measured, it changes no judgement of the validity suite (edge+visibility already ranks a
/// grainy TF below its smooth original) and it holds the search near the linear combinations
/// (fuse 1/1 on the sample CT: energy 1.04 with it, 0.56 without; the result without it is no
/// grainier than the bone source; docs/metric-check.md).
struct EnergySpec {
    std::string metric = "edge";
    bool visibility = true;
    bool smooth = false;
    [[nodiscard]] std::string name() const;
};

/// Throws InputError for an unknown metric or suffix, naming the known ones.
EnergySpec parseEnergy(std::string_view name);
/// "edge+visibility".
std::string defaultEnergy();
/// Every metric alone, then the default and the default with +smooth; for help texts and the
/// validity suite.
std::vector<std::string> energyNames();

/// Weights of the object-space terms when the spec enables them.
inline constexpr double kVisibilityWeight = 1.0;
inline constexpr double kSmoothnessWeight = 0.5;

struct EnergyTerm {
    std::size_t source = 0;    ///< index into the prepared sources
    double coefficient = 1.0;  ///< c
    double target = 1.0;       ///< t
};

/// The visibility side of a fuse or blend term (see above).
struct VisibilityTerm {
    std::size_t term = 0;        ///< the image term it belongs to
    int column = 0;              ///< the source TF's column in VisibleWeights
    std::optional<Mask> region;  ///< the selected feature; empty = the whole image
    double low = 0, high = 1;    ///< W in the other sources' images, in its own
    double share = 1;            ///< f_k
    double coefficient = 1;      ///< c of its term
};

/// The progress side of a blend (see above).
struct BlendProgressTerm {
    std::size_t termA = 0, termB = 0;  ///< the blend's two image terms
    std::vector<float> labA;           ///< source A in CIELAB, 3 floats per pixel
    std::vector<float> toB;            ///< (B - A) / |B - A|^2 per pixel (0 where they agree)
    std::vector<float> length;         ///< |B - A| per pixel (0 outside the region)
    double norm = 1;                   ///< sum |B - A| (> 0)
    double target = 0.5;               ///< a_B / (a_A + a_B)
};

/// Builds the progress term of a blend of images a and b (same size) over a region (null = the
/// whole image). Returns nothing when the two images do not differ inside it.
std::optional<BlendProgressTerm> makeBlendProgress(std::size_t termA, std::size_t termB,
                                                   const Image& a, const Image& b,
                                                   const Mask* region, double target);
/// p of a target image (unclamped: overshooting either source counts).
double blendProgress(const BlendProgressTerm& term, const Image& target);

/// Presence of a visibility term in `visible`: (W - low) / (high - low) clamped to [0, 1].
double presence(const VisibilityTerm& term, const VisibleWeights& visible);

class EditEnergy {
  public:
    /// Throws InputError when a source is not scorable (its problem(), e.g. no edges inside its
    /// mask), Error when a term names a missing source or term.
    EditEnergy(std::shared_ptr<const SimilarityMetric> metric,
               std::vector<std::unique_ptr<PreparedSource>> sources, std::vector<EnergyTerm> terms,
               std::vector<VisibilityTerm> visibility = {}, double visibilityWeight = 0.0,
               std::vector<BlendProgressTerm> progress = {});

    struct Value {
        double energy = 0;               ///< image + visibility
        double image = 0;                ///< sum of the image terms
        double visibility = 0;           ///< the visibility and blend-progress terms (weighted)
        std::vector<double> similarity;  ///< per term
        /// Per term: fuse, the visibility presence P; blend, the progress towards its source
        /// (1 - p for A, p for B); -1 where the term has neither.
        std::vector<double> presence;
    };
    /// Thread-safe. `visible` may be null (no visibility measured: that term is 0; blend progress
    /// is measured on the image and still counts). Throws InputError when the target's size
    /// differs from the sources'.
    [[nodiscard]] Value evaluate(const Image& target, const VisibleWeights* visible) const;

    [[nodiscard]] const SimilarityMetric& metric() const { return *metric_; }
    [[nodiscard]] const std::vector<EnergyTerm>& terms() const { return terms_; }
    [[nodiscard]] const std::vector<VisibilityTerm>& visibilityTerms() const { return visibility_; }
    [[nodiscard]] double visibilityWeight() const { return visibilityWeight_; }
    [[nodiscard]] const PreparedSource& source(std::size_t i) const { return *sources_[i]; }
    [[nodiscard]] std::size_t sourceCount() const { return sources_.size(); }

  private:
    std::shared_ptr<const SimilarityMetric> metric_;
    std::vector<std::unique_ptr<PreparedSource>> sources_;
    std::vector<EnergyTerm> terms_;
    std::vector<VisibilityTerm> visibility_;
    double visibilityWeight_;
    std::vector<BlendProgressTerm> progress_;
};

/// Total variation of opacity along the value axis of a LUT (summed over gradient rows): the
/// roughness the "+smooth" prior compares with the sources' sum.
double opacityVariation(const Lut& lut);

/// The "+smooth" prior: weight * max(0, variation / reference - 1), reference = the sum of the
/// sources' variations (no linear combination of the sources with weights <= 1 exceeds it).
double roughnessPenalty(double variation, double reference, double weight = kSmoothnessWeight);

}  // namespace tfs
