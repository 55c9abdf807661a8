#pragma once
// How long each frame of a tweened animation stays on screen: the one rule the CLI's export,
// the studio's ruler and its export share.
#include <vector>

#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {

/// Per-frame display durations (seconds): 1 / fps per frame plus each keyframe's hold (unless
/// the sequence's holds became frames), then the animation's fisheye warp (total kept) when it
/// has one. Throws nothing but std::bad_alloc.
std::vector<double> frameDurations(const Animation& animation, const Sequence& sequence);

}  // namespace tfs::timeline
