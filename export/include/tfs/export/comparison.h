#pragma once
// The comparison video of `tfstudio-cli compare`: the same keyframes tweened by several methods
// (linear TF interpolation, optimal transport, similarity) side by side, each column titled and
// captioned, above a plot of their smoothness curves.
#include <filesystem>
#include <string>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/export/pipeline.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::video {

inline constexpr const char* kLinearLabel = "Linear TF interpolation";
inline constexpr const char* kTransportLabel = "Optimal transport";
inline constexpr const char* kSimilarityLabel = "Similarity tweening";

/// The column title of a tween method (the labels above).
const char* columnTitle(timeline::TweenMethod method);

struct ComparisonSettings {
    EncoderSettings encoder;  ///< codec, quality, fps; the size follows from the layout
    OverlaySettings overlay{true, true};
    PipelineOptions pipeline;
};

/// One column of the comparison: its title and the tween it shows.
struct ComparisonColumn {
    std::string title;
    const timeline::Sequence* sequence = nullptr;
};

/// One composed frame: a title above each panel, the panels left to right (captions burned in
/// when asked), the plot centred below (scaled down when wider than the panels), the progress bar
/// at the bottom. Width and height are even (yuv420). Throws Error when there are no panels, the
/// panels differ in size, or titles and panels differ in number.
Image comparisonFrame(const std::vector<Image>& panels, const std::vector<std::string>& titles,
                      const Image& plot, const Caption& caption, double progress,
                      const OverlaySettings& overlay, const text::Font& titleFont,
                      const text::Font& captionFont);

/// Writes the comparison of the columns' tweens of `animation` (equal frame counts) to `out`,
/// frame j for durations[j]; the captions follow the first column's frames. Throws InputError
/// when there is no column or the frame counts differ, and as encodeFrames.
int writeComparison(const timeline::Animation& animation,
                    const std::vector<ComparisonColumn>& columns, const Image& plot,
                    const std::vector<double>& durations, const std::filesystem::path& out,
                    const ComparisonSettings& settings);

}  // namespace tfs::video
