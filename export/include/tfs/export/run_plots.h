#pragma once
// The plots a tween or comparison run writes beside its frames: how close each frame came to
// its targets, and how evenly the frames change.
#include <string>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/timeline/sequence_metrics.h"

namespace tfs::video {

/// S of each frame to the previous / next keyframe (red / blue) beside their targets (dashed),
/// under `title`. Throws Error when no font is found.
Image similarityPlot(const timeline::SequenceMetrics& metrics, const std::string& title);

/// Plot of the consecutive-frame change (mean delta E) of several runs, one colour each
/// (orange, green, purple, black), named in the legend with their non-uniformity. Throws Error
/// when no font is found.
Image changePlot(const std::vector<const timeline::SequenceMetrics*>& runs,
                 const std::vector<std::string>& names = {});

}  // namespace tfs::video
