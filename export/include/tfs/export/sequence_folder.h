#pragma once
// A tweened animation as a folder of images and numbers: what `tfstudio-cli tween` and each
// method of `compare` write.
#include <filesystem>
#include <vector>

#include "tfs/render/renderer.h"
#include "tfs/timeline/sequence_metrics.h"
#include "tfs/timeline/tween.h"

namespace tfs::video {

struct FolderExport {
    timeline::Sequence sequence;
    timeline::SequenceMetrics metrics;
    std::vector<double> durations;  ///< timeline::frameDurations
    double seconds = 0;             ///< tweening, wall clock
};

/// Tweens `animation` (LOD already applied) and writes into `out` (created if missing):
/// frame_0000.png ..., frame_0000.tf.json ..., durations.json, metrics.json and similarity.png
/// (similarityPlot). Throws InputError (unwritable folder, the edits), what tweenAnimation
/// throws, and Error when no font is found for the plot.
FolderExport exportFolder(const PreparedVolume& volume, const timeline::Animation& animation,
                          const timeline::SequenceOptions& options,
                          const std::filesystem::path& out);

}  // namespace tfs::video
