#pragma once
// The comparison video of `tfstudio-cli compare`: the same keyframes tweened by linear TF
// interpolation (left) and by similarity (right), each labelled and captioned, above a plot of
// their smoothness curves.
#include <filesystem>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/export/pipeline.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::video {

inline constexpr const char* kLinearLabel = "Linear TF interpolation";
inline constexpr const char* kSimilarityLabel = "Similarity tweening";

struct ComparisonSettings {
    EncoderSettings encoder;  ///< codec, quality, fps; the size follows from the layout
    OverlaySettings overlay{true, true};
    PipelineOptions pipeline;
};

/// One composed frame: titles above both panels, the panels (captions burned in when asked), the
/// plot centred below (scaled down when wider than the panels), the progress bar at the bottom.
/// Width and height are even (yuv420). Throws Error when the panels differ in size.
Image comparisonFrame(const Image& linear, const Image& similarity, const Image& plot,
                      const Caption& caption, double progress, const OverlaySettings& overlay,
                      const text::Font& titleFont, const text::Font& captionFont);

/// Writes the comparison of two tweens of `animation` (equal frame counts) to `out`, frame j for
/// durations[j]. Throws InputError when the frame counts differ, and as encodeFrames.
int writeComparison(const timeline::Animation& animation, const timeline::Sequence& linear,
                    const timeline::Sequence& similarity, const Image& plot,
                    const std::vector<double>& durations, const std::filesystem::path& out,
                    const ComparisonSettings& settings);

}  // namespace tfs::video
