#pragma once
// Tweening between keyframes (paper 7.2.1). Linear: interpolated TFs. Similarity: every
// in-between is a blend edit of the two keyframes solved by the GA, with the measures that make
// it usable on real data: alphas mapped onto the reachable similarity range, frames solved in
// order with a warm start and a coherence term, a monotonicity check, and a content-hash cache.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/optimize/optimizer.h"
#include "tfs/render/renderer.h"
#include "tfs/timeline/cache_key.h"
#include "tfs/timeline/project.h"

namespace tfs::timeline {

/// Where a tween run is, for a progress display (TweenOptions::onProgress). Only similarity
/// in-betweens count as work: linear and ot ones take milliseconds.
struct TweenProgress {
    int segment = 0, segments = 1;           ///< the segment being solved (0-based), of the run's
    int inBetween = 0, inBetweens = 0;       ///< 1-based, of that segment's
    int generation = 0, maxGenerations = 0;  ///< of that in-between's search
    int solved = 0, toSolve = 0;  ///< similarity in-betweens finished, and in the whole run
    double fraction = 0;          ///< of the run's work done, 0..1
    double elapsed = 0;           ///< seconds since the run began
    double eta = -1;              ///< seconds left, from the in-betweens solved; -1 until one is
};

using TweenProgressCallback = std::function<void(const TweenProgress&)>;

/// `report`, passed a progress at most once every `seconds` of the run (TweenProgress::elapsed)
/// and always when the count of solved in-betweens changed: for displays that cannot take
/// every generation (a small search reports hundreds a second). `seconds` may be infinite
/// (solved in-betweens only). Call the result from one thread, as the tween does.
TweenProgressCallback throttled(TweenProgressCallback report, double seconds);

struct TweenOptions {
    std::string metric = "edge+visibility";  ///< the energy (tfs/edit/energy.h)
    /// Per in-between frame: the edit's GA capped at 25 generations. Each in-between starts
    /// from the frame before it, so its search needs far fewer than an edit's: on the sample's
    /// skin -> bone segment 25 generations gave non-uniformity 0.243 against 0.252 with 100
    /// (15: 0.285, 20: 0.268), in 45 % of the CPU time (docs/benchmarks.md, Tweening).
    OptimizerSettings optimizer = [] {
        OptimizerSettings s;
        s.maxGenerations = 25;
        return s;
    }();
    /// Target S_k = floor_k + a_k (1 - floor_k), floor_k = S of the other keyframe against k;
    /// false = the paper's literal targets S_k = a_k.
    bool mapTargets = true;
    bool warmStart = true;  ///< seed each frame's GA with the previous frame's TF
    /// Pull towards the previous frame's TF; 0 = off (the default: measured on the three
    /// sample segments with the default energy, the pull made frames lag and then jump,
    /// non-uniformity 0.47 against 0.27 off on the skin -> bone segments; docs/timeline.md).
    double coherenceWeight = 0.0;
    /// Allowed rise of S to the first keyframe (and fall of S to the second) from one frame to
    /// the next before the frame is re-solved (coherence x 4), then held at the previous frame.
    double monotoneTolerance = 0.02;
    std::filesystem::path cacheDir;  ///< where solved segments are kept; empty = no cache
    /// Asked before every in-between and between the generations of its search; false cancels
    /// (tweenSegment throws Cancelled, writing nothing to the cache). Empty = never cancelled.
    std::function<bool()> keepGoing;
    /// Told after every generation of every similarity in-between and when each is done, on the
    /// thread that tweens. Empty = no reports.
    TweenProgressCallback onProgress;
    /// Identity of the volume in the cache key (e.g. path, size and mtime of the file).
    std::string volumeKey;
    /// false: frames that need no render to be made (keyframes, linear and ot in-betweens, cache
    /// hits) get no image. For work that needs the frames' TFs only: a chunk of an export
    /// renders its own frames at the export size, and renders nothing else.
    bool images = true;
    /// A similarity segment missing from the cache throws InputError instead of being solved
    /// (export --assemble solves and renders nothing).
    bool cacheOnly = false;
};

struct Frame {
    TransferFunction tf;
    Camera camera;
    Image image;
    int segment = 0;  ///< the segment this frame belongs to
    int step = 0;     ///< i in 0..N (0 = the segment's first keyframe, N = its second)
    int steps = 1;    ///< N
    bool keyframe = false;
    double alpha = 0;  ///< eased i / N: the second keyframe's share
    /// What the frame aimed at: S to the segment's first / second keyframe (linear tweens: the
    /// ideal ramps 1 - alpha and alpha).
    double target1 = 1, target2 = 0;
    std::string note;   ///< similarity: "solved", "re-solved" or "held" (monotonicity fix)
    double time = 0;    ///< seconds on the animation's time axis (applyTracks)
    Clipping clipping;  ///< from the clipping track (the image is rendered with it)
};

struct SegmentTween {
    std::vector<Frame> inBetweens;  ///< steps 1..N-1
    double floor1 = 0, floor2 = 0;  ///< S of keyframe 2 against 1, of 1 against 2
    bool cacheHit = false;
    int resolved = 0, held = 0;  ///< frames the monotonicity fix touched
    double seconds = 0;          ///< wall clock, the solve or the cache read and re-render
    std::string cacheKey;        ///< hex content hash (empty without a cache)
    /// Even pacing: the coefficient of variation of the segment's delta E steps at the solved
    /// alphas and after re-timing (both 0 when not paced).
    bool paced = false;
    double paceBefore = 0, paceAfter = 0;
    int paceRenders = 0;  ///< path renders the pacing spent
};

/// Tweens one segment from p1 to p2. `camera` is the animation's (keyframe cameras override it
/// and are interpolated); `render` gives the image size. Throws InputError from the edit (e.g. a
/// keyframe image without edges) or for an unwritable cache folder.
SegmentTween tweenSegment(const PreparedVolume& volume, const Keyframe& p1, const Keyframe& p2,
                          const Segment& segment, const Camera& camera,
                          const RenderSettings& render, const TweenOptions& options);

struct SequenceOptions {
    TweenOptions tween;
    std::optional<TweenMethod> method;  ///< overrides every segment's method
    Pace pace = Pace::Alpha;            ///< Even: re-time every segment (pacing.h)
    /// Even pacing keeps S to the keyframes monotone (tween.metric, tween.monotoneTolerance),
    /// at some cost in evenness; see PacingOptions::metric.
    bool monotonePacing = false;
};

struct Sequence {
    std::vector<Frame> frames;  ///< keyframe 0, then each segment's in-betweens and keyframe
    std::vector<SegmentTween> segments;
    /// Holds became frames of 1 / fps (applyTracks, when a camera or clipping track moves
    /// during them): frameDurations then adds no hold.
    bool holdsExpanded = false;
};

/// Sets every frame's time and, when the animation has a camera or clipping track, its camera
/// and clipping from the tracks at that time, re-rendering the frames that changed; each hold
/// then becomes frames of 1 / fps (copies of the keyframe, note "hold") so the view keeps
/// moving through it. Throws InputError from the renderer (e.g. a crop box outside the volume).
void applyTracks(const PreparedVolume& volume, const Animation& animation, Sequence& sequence);

/// Tweens every segment of the animation (LOD merges are not applied here: see lod.h), then
/// applies its tracks (applyTracks). The TF track is tweened under its own cameras, unclipped.
/// Even pacing renders its paths whatever tween.images says. Throws what tweenSegment throws;
/// with tween.cacheOnly, InputError naming the first segment missing from the cache.
Sequence tweenAnimation(const PreparedVolume& volume, const Animation& animation,
                        const SequenceOptions& options);

/// Tweens segments first..last (0-based, inclusive) alone, as tweenAnimation would (same cache
/// keys), without images: what a farm's tween job does to fill the cache. Throws InputError for
/// a range outside the animation's segments, and what tweenSegment throws.
std::vector<SegmentTween> tweenSegments(const PreparedVolume& volume, const Animation& animation,
                                        const SequenceOptions& options, int first, int last);

/// Frames of the tweened sequence (keyframes included): 1 + the sum of the segments' steps.
int sequenceLength(const Animation& animation);

/// The render settings of an animation's frames (its size; the engine's defaults otherwise).
RenderSettings renderSettings(const Animation& animation);

/// Keyframe p1's (second = false) or p2's TF as a similarity in-between of the two holds it:
/// for 2D TFs both keyframes' widgets, p1's first, the other keyframe's at zero opacity (which
/// renders the same), so that it seeds the blend's genome and interpolates widget by widget
/// with the solved frames. 1D TFs are returned unchanged.
TransferFunction blendForm(const Keyframe& p1, const Keyframe& p2, bool second);

}  // namespace tfs::timeline
