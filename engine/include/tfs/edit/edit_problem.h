#pragma once
// One edit's energy, set up once: the distinct source TFs and their genome, the ray cache of the
// target view, the source images prepared for the metric, the visibility term normalised on the
// source images. runEdit minimises it; the metric validity suite (validity.h) ranks candidate
// TFs and images with it, so both judge exactly the same energy.
#include <memory>
#include <span>
#include <vector>

#include "tfs/edit/edit.h"
#include "tfs/edit/energy.h"
#include "tfs/edit/tf_encoding.h"
#include "tfs/render/ray_cache.h"
#include "tfs/render/visibility.h"

namespace tfs {

class EditProblem {
  public:
    struct Options {
        /// Cache only the samples a candidate of the genome can make visible (the search); false
        /// keeps every sample, so any TF renders exactly (the validity suite's candidates).
        bool restrictToGenome = true;
        /// Where the ray cache comes from and is kept (a run of edits from one view); null
        /// builds the edit's own.
        RayCacheStore* rayCaches = nullptr;
    };

    /// Throws InputError for a bad request (see runEdit) or an energy name parseEnergy refuses.
    EditProblem(const PreparedVolume& volume, const EditRequest& request);
    EditProblem(const PreparedVolume& volume, const EditRequest& request, Options options);
    ~EditProblem();
    EditProblem(const EditProblem&) = delete;
    EditProblem& operator=(const EditProblem&) = delete;

    struct Evaluation {
        double energy = 0;  ///< the sum of the parts below
        double image = 0, visibility = 0, smoothness = 0, coherence = 0;
        std::vector<double> similarity;  ///< per term
        std::vector<double> presence;    ///< per term; -1 where it has no visibility side
    };

    /// Renders a LUT on domain() through the cache (threads as RayCache::render: 1 = the calling
    /// thread) and scores it; the image and what each source put on screen are returned through
    /// the optional pointers. Thread-safe.
    Evaluation evaluate(const Lut& lut, int threads = 1, Image* image = nullptr,
                        VisibleWeights* visible = nullptr) const;
    /// Evaluations of several LUTs, each exactly what evaluate(*luts[i]) gives, with their
    /// images rendered several in a pass (RayCache::renderBatch; the search's inner loop).
    /// `scratch` (optional) keeps the visibility buffers between calls. Thread-safe with a scratch
    /// per thread.
    [[nodiscard]] std::vector<Evaluation> evaluateBatch(
        std::span<const Lut* const> luts, std::vector<VisibleWeights>* scratch = nullptr) const;
    /// The image terms of an image no TF made (noise, a shifted copy): the object-space parts
    /// are 0. Throws InputError for an image of another size.
    [[nodiscard]] Evaluation evaluateImage(const Image& image) const;

    [[nodiscard]] const EnergySpec& spec() const;
    [[nodiscard]] const EditEnergy& energy() const;
    [[nodiscard]] const RayCache& cache() const;
    [[nodiscard]] const LutDomain& domain() const;
    [[nodiscard]] TfEncoding& encoding();
    /// The distinct source TFs in request order (the linear baseline's weights follow them).
    [[nodiscard]] const std::vector<TransferFunction>& distinctTfs() const;
    /// Per term: label, role, coefficient, target, floor and cross-similarities filled.
    [[nodiscard]] const std::vector<TermReport>& terms() const;
    /// Per term, its source image from the target camera.
    [[nodiscard]] const std::vector<Image>& sourceImages() const;
    /// Per term, the attribution column of its source (-1 for delete terms) and its region.
    [[nodiscard]] int column(std::size_t term) const;
    [[nodiscard]] const VisibilityAttribution& attribution() const;
    /// Per term, the share of the composited opacity that its source's TF classifies, inside its
    /// mask or, without one, where its own source image shows its material (opacity > 0.05);
    /// -1 for delete terms.
    [[nodiscard]] std::vector<double> visibilityShares(const VisibleWeights& visible) const;
    /// A line per limitation met while setting up (e.g. visibility off for > 8 sources).
    [[nodiscard]] const std::vector<std::string>& notes() const;

  private:
    Evaluation score(const Lut& lut, const Image& image, const VisibleWeights* visible) const;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace tfs
