#pragma once
// One DVRI edit (paper sections 4-6): fuse, blend and delete operations on source images become
// one energy; the TF producer searches the TF whose image minimises it, starting from (and never
// worse than) the best linear combination of the source TFs.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/core/image.h"
#include "tfs/optimize/optimizer.h"
#include "tfs/render/renderer.h"
#include "tfs/similarity/metric.h"
#include "tfs/tf/transfer_function.h"

namespace tfs {

class RayCacheStore;

enum class EditOp { Fuse, Blend, Delete };
const char* toString(EditOp op);

struct EditSource {
    std::string label;  ///< e.g. the TF's file name, for messages and reports
    TransferFunction tf;
    double weight = 1.0;           ///< fuse: the vote V_k; blend: alpha_k; delete: unused
    std::optional<Mask> mask;      ///< fuse/blend: the feature; delete: region A to remove
    std::optional<Camera> camera;  ///< the view the source (and its mask) was made in
    /// fuse/blend: the similarity aimed at, when it differs from the weight (the timeline maps
    /// alphas onto the reachable range); the term is then weight * |target - S|.
    std::optional<double> target;
};

struct EditOperation {
    EditOp op = EditOp::Fuse;
    std::vector<EditSource> sources;  ///< fuse: >= 1; blend: 2; delete: 1 (with mask)
};

struct EditRequest {
    std::vector<EditOperation> operations;
    Camera camera;          ///< the common target view
    RenderSettings render;  ///< the optimisation image (the paper uses 256 x 256)
    /// The energy (energy.h): an image metric, optionally "+visibility" and "+smooth".
    std::string metric = "edge+visibility";
    MetricOptions metricOptions;
    std::string optimizer = "ga";
    OptimizerSettings optimizerSettings;
    int linearSteps = 0;  ///< weight-grid steps per source for the linear baseline; 0 = auto
    /// TFs put into the initial population (encoded onto the genome): a warm start, e.g. the
    /// previous in-between frame's TF. Must be of the sources' kind.
    std::vector<TransferFunction> warmStart;
    /// Adds coherenceWeight * mean |opacity - opacity of coherenceTo| over the classification
    /// grid to the energy (and to the linear baseline's): keeps consecutive frames of an
    /// animation close. 0 = off.
    double coherenceWeight = 0.0;
    std::optional<TransferFunction> coherenceTo;
};

/// What one energy term measured.
struct TermReport {
    std::size_t operation = 0, source = 0;  ///< indices in the request
    std::string label, role;                ///< role: "vote", "alpha", "remove", "keep"
    double coefficient = 0, target = 0, similarity = 0;
    double floor = 0;           ///< S of a blank (background) image
    std::vector<double> cross;  ///< S of every term's source image against this one
    /// The visibility term's presence P (energy.h), -1 when the term has no visibility side.
    double presence = -1;
    /// Share of the composited opacity that the term's source TF classifies (visibility.h),
    /// inside its mask or, without one, where its own image shows it; -1 for delete terms.
    double visibilityShare = -1;
};

struct LinearBaseline {
    std::vector<double> weights;  ///< one per distinct source TF, in request order
    double energy = 0;
    std::vector<double> similarity;        ///< per term
    std::vector<double> visibilityShares;  ///< per term, as TermReport::visibilityShare
    TransferFunction tf;
    Image image;
};

struct EditResult {
    TransferFunction tf;
    Image image;  ///< at the optimisation size
    double energy = 0;
    /// The parts of `energy`: image terms, visibility term, roughness prior, coherence term.
    double imageEnergy = 0, visibilityEnergy = 0, smoothness = 0, coherence = 0;
    std::vector<TermReport> terms;
    LinearBaseline linear;
    std::vector<Image> sourceImages;  ///< per term source, from the target camera
    std::string metric, optimizer;
    int generations = 0;
    long evaluations = 0;  ///< GA energy evaluations (the linear grid's are apart)
    long linearEvaluations = 0;
    double seconds = 0;        ///< whole edit, wall clock
    double searchSeconds = 0;  ///< the optimizer alone
    std::vector<double> bestPerGeneration, meanPerGeneration;
    std::string stopReason;
    std::size_t genomeSize = 0;
    std::size_t cachedSamples = 0;
    std::vector<std::string> notes;  ///< limitations met (EditProblem::notes)
};

/// Runs the edit. Throws InputError for bad requests (a vote or alpha outside [0, 1], a blend
/// without exactly two sources, a delete without a region, a mask of the wrong size or empty, a
/// source the metric cannot score inside its mask, an unknown energy), Cancelled when onProgress
/// returns false.
EditResult runEdit(const PreparedVolume& volume, const EditRequest& request,
                   const ProgressCallback& onProgress = {});

/// Receives the best TF so far once per generation, decoded by the edit's own encoding (whose
/// bounds the best linear combination may have widened), so a live preview shows exactly what
/// the search holds. Called on the thread that runs the edit, before onProgress.
using BestTfCallback = std::function<void(const TransferFunction&)>;
/// As above, with the best TF reported as the search goes. Throws as above.
EditResult runEdit(const PreparedVolume& volume, const EditRequest& request,
                   const ProgressCallback& onProgress, const BestTfCallback& onBestTf);
/// As above, taking the ray cache from `rayCaches` (and keeping it there) when it holds one for
/// the edit's view: a run of edits from one view casts its rays once. Throws as above.
EditResult runEdit(const PreparedVolume& volume, const EditRequest& request,
                   const ProgressCallback& onProgress, const BestTfCallback& onBestTf,
                   RayCacheStore* rayCaches);

}  // namespace tfs
