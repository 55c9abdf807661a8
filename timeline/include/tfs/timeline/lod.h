#pragma once
// LOD on the timeline (paper 7.2.2): a run of successive keyframes becomes one keyframe made by
// the fuse edit with per-keyframe votes; the neighbouring segments then tween to the new one.
#include "tfs/optimize/optimizer.h"
#include "tfs/render/renderer.h"
#include "tfs/timeline/project.h"

namespace tfs::timeline {

/// Replaces keyframes first..last (inclusive) by `merged`. The segments inside the run go; the
/// segment into the run (first - 1 -> first) and out of it (last -> last + 1) now end/start at
/// the merged keyframe. A fisheye focus inside the run moves to the merged keyframe, one after
/// it shifts down. Throws InputError when the run is out of range or first >= last.
void replaceRun(Animation& animation, int first, int last, Keyframe merged);

/// The fused keyframe of a merge: a fuse edit of the run's TFs with their votes, seen from the
/// animation's camera at its size; role focus when any merged keyframe is, hold the sum of theirs.
/// Throws InputError from the edit.
Keyframe fuseKeyframes(const PreparedVolume& volume, const Animation& animation,
                       const LodMerge& merge, const OptimizerSettings& optimizer,
                       const std::string& metric = "edge+visibility");

/// Applies every merge of animation.lod (last first, so earlier indices stay valid) and clears
/// the list. Throws InputError (validate(), the edits).
void applyLod(Animation& animation, const PreparedVolume& volume,
              const OptimizerSettings& optimizer, const std::string& metric = "edge+visibility");

}  // namespace tfs::timeline
