#pragma once
// Writing a tweened animation to a folder: what `tfstudio-cli tween` and `compare` produce.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/volume.h"
#include "tfs/render/renderer.h"
#include "tfs/timeline/sequence_metrics.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {

/// Per-frame display durations (seconds): 1 / fps per frame plus each keyframe's hold (unless
/// the sequence's holds became frames), then the animation's fisheye warp (total kept) when it
/// has one.
std::vector<double> frameDurations(const Animation& animation, const Sequence& sequence);

struct ExportSummary {
    Sequence sequence;
    SequenceMetrics metrics;
    std::vector<double> durations;
    double seconds = 0;  ///< tweening, wall clock
};

/// Tweens `animation` (LOD already applied) and writes into `out` (created if missing):
/// frame_0000.png ..., frame_0000.tf.json ..., durations.json, metrics.json and similarity.png
/// (S to the previous / next keyframe, red / blue, beside their targets, dashed). Throws
/// InputError (unwritable folder, the edits), what tweenAnimation throws, and Error when no font
/// is found for the plot.
ExportSummary exportAnimation(const PreparedVolume& volume, const Animation& animation,
                              const SequenceOptions& options, const std::filesystem::path& out);

/// What the command line chooses for a tween or comparison run, before it becomes options.
struct RunChoices {
    std::string outDir, method, pace = "alpha";
    std::string cacheDir;  ///< the tween cache; empty = OUTDIR/.cache
    std::optional<std::uint64_t> seed;
    std::optional<int> generations, population;
    double coherence = 0.0;
    bool noWarmStart = false, literalTargets = false, noCache = false, monotonePacing = false;
};

/// Options for a run: the cache in cacheDir, else OUTDIR/.cache, unless noCache. Throws InputError
/// naming the flag for an unknown method, a pace other than alpha or even, or a negative coherence.
SequenceOptions runOptions(const RunChoices& choices, const std::string& volumeKey);

/// The volume's identity for the tween cache: a hash of its dims, spacing, origin and voxels
/// (so a changed data file behind an unchanged header is noticed).
std::string volumeKey(const Volume& volume);

/// What `tween` and `compare` start from: the project with its LOD merges applied, its volume
/// made ready for rendering, and the run's options. The flags are checked before the volume is
/// read. Throws InputError (bad flags, project, volume or TF files, a clipping key's crop box
/// outside the volume).
struct LoadedRun {
    Animation animation;
    PreparedVolume volume;
    SequenceOptions options;
    std::vector<std::string> notices;  ///< one line each, from reading the volume and views
};
LoadedRun loadRun(const std::filesystem::path& project, const RunChoices& choices);

/// Plot of the consecutive-frame change (mean delta E) of several runs, one colour each
/// (orange, green, purple, black), named in the legend with their non-uniformity. Throws Error
/// when no font is found.
Image changePlot(const std::vector<const SequenceMetrics*>& runs,
                 const std::vector<std::string>& names = {});

}  // namespace tfs::timeline
