#pragma once
// Even pacing (issue 5): re-timing a segment's in-betweens so that the image changes by equal
// steps. Viewers judge smoothness by what they see, and equal steps in alpha are not equal steps
// on screen (linear interpolation of skin -> bone shows nearly all its change in the last step).
// The segment's path is rendered finely, the cumulative change along it (mean CIELAB delta E,
// the metric of sequence_metrics.h) is measured, and the frames are placed at equal cumulative
// steps; the placement is then re-measured and corrected, because delta E is not additive where
// a pixel's colour goes one way and then back.
#include <string>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/transfer_function.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {

const char* toString(Pace pace);
/// Throws InputError naming `what` for a name other than alpha or even.
Pace parsePace(const std::string& name, const std::string& what);

/// The inverse of a piecewise-linear cumulative change curve. `positions` ascend from 0 to 1;
/// `steps[j]` >= 0 is the change from sample j to j + 1. Returns, for each fraction f in [0, 1],
/// the position at which the cumulative change reaches f times the total (the start of a
/// stretch without change when f falls on one; f itself when nothing changes at all). Throws
/// Error for mismatched sizes, positions that do not ascend from 0 to 1, or a negative step.
std::vector<double> equalChangePositions(const std::vector<double>& positions,
                                         const std::vector<double>& steps,
                                         const std::vector<double>& fractions);

/// A segment's path in TF space: TFs at ascending knot positions in [0, 1] (linear and
/// optimal-transport tweens: the two keyframes at 0 and 1; similarity tween: the keyframes and the
/// solved in-betweens at their alphas), interpolated between knots linearly, or by optimal
/// transport (transport.h) when `transport` is set; the camera moves along the orbit c1 -> c2.
struct TweenPath {
    std::vector<double> knots;
    std::vector<TransferFunction> tfs;
    Camera c1, c2;
    bool transport = false;
};
/// The TF at position u (clamped to [0, 1]). Throws Error when knots and TFs differ in number,
/// InputError when neighbouring knots mix 1D and 2D TFs.
TransferFunction tfAt(const TweenPath& path, double u);

struct PacingOptions {
    int samplesPerStep = 4;  ///< fine path samples per frame step (besides the knots)
    int refinements = 3;     ///< passes that re-measure the chosen frames and correct them
    double goal = 0.02;      ///< stop refining once the steps' coefficient of variation is below
    /// When set, frames are kept monotone in this metric's S to the keyframes (S to p1 never
    /// rises, to p2 never falls by more than monotoneTolerance, keyframes included): each frame
    /// is snapped to the nearest path sample that keeps it so. Empty = no such constraint.
    std::string metric;
    double monotoneTolerance = 0.02;
};

struct PacingReport {
    std::vector<double> positions;  ///< the chosen path positions, 0 ... 1 (N + 1 of them)
    double before = 0, after = 0;   ///< coefficient of variation of the steps, alpha vs even
    int renders = 0;                ///< path renders spent
};

/// Re-times `tween`'s in-betweens (solved at their alphas) to equal image change along the path
/// through them: each frame's alpha becomes its path position (eased: frame i sits where the
/// cumulative change reaches ease(i / N) of the total), its TF, camera and image follow, and its
/// targets are the segment's targets at that position (mapped onto the reachable range when
/// `mappedTargets`, using tween.floor1/floor2). Throws what rendering throws.
PacingReport paceSegment(const PreparedVolume& volume, const Keyframe& p1, const Keyframe& p2,
                         const Segment& segment, const Camera& camera, const RenderSettings& render,
                         bool mappedTargets, SegmentTween& tween,
                         const PacingOptions& options = {});

}  // namespace tfs::timeline
