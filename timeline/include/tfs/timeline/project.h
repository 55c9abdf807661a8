#pragma once
// An animation as data (paper section 7.2): keyframe TFs, the segments that tween between them,
// LOD merges, the fisheye time warp and the render settings, read from and written to the JSON
// project file documented in docs/formats.md ("## Timeline").
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/core/views.h"
#include "tfs/tf/transfer_function.h"
#include "tfs/timeline/tracks.h"

namespace tfs::timeline {

/// The project format version this build writes; newer files are refused. Version 1 (keyframes
/// + segments with frame counts) is read and migrated: version 2 keeps the TF track's keys at
/// times in seconds and adds the camera, clipping and caption tracks (docs/formats.md).
inline constexpr int kProjectVersion = 2;

enum class Role { Context, Focus };
/// Linear TF interpolation, optimal transport of the opacity mass (transport.h, file name "ot"),
/// or blend edits solved by similarity (tween.h).
enum class TweenMethod { Linear, Similarity, OptimalTransport };
enum class Easing { Linear, Smoothstep, EaseIn, EaseOut };
/// How in-betweens are timed: at their alphas, or re-timed to equal image change (pacing.h).
enum class Pace { Alpha, Even };

const char* toString(Role role);
const char* toString(TweenMethod method);
const char* toString(Easing easing);
/// Throw InputError naming `what` for an unknown name.
TweenMethod parseMethod(const std::string& name, const std::string& what);
Easing parseEasing(const std::string& name, const std::string& what);

struct Keyframe {
    TransferFunction tf;
    std::filesystem::path tfPath;  ///< where tf came from; empty = written inline
    std::optional<Camera> camera;  ///< empty = the animation's camera
    /// A named view (`"camera": {"view": "anterior", ...}`): the camera's angles come from the
    /// volume's patient frame, set by resolveNamedViews once the volume is loaded.
    std::optional<NamedView> view;
    double hold = 0.0;  ///< seconds the keyframe stays on screen beyond one frame
    Role role = Role::Context;
    std::string label;
};

/// The tween from keyframe k to k + 1. `frames` is the paper's N: steps i = 0..N with i = 0 the
/// first keyframe and i = N the second, so the segment holds N - 1 in-betweens.
/// At most this many steps per segment (33 s at 30 fps).
inline constexpr int kMaxSegmentFrames = 1000;

struct Segment {
    TweenMethod method = TweenMethod::Similarity;
    int frames = 10;
    Easing easing = Easing::Linear;
    friend bool operator==(const Segment&, const Segment&) = default;
};

struct LodMerge {
    std::vector<int> merge;     ///< successive keyframe indices, ascending
    std::vector<double> votes;  ///< one per merged keyframe, in [0, 1]
};

struct Fisheye {
    int focus = 0;            ///< keyframe index (in the project's original list)
    double distortion = 3.0;  ///< Sarkar & Brown's d >= 0; 0 = no warp
};

struct Animation {
    std::filesystem::path volume;  ///< absolute once loaded
    Camera camera;
    std::optional<NamedView> view;  ///< the camera as a named view (see Keyframe::view)
    int width = 256, height = 256;
    double fps = 30.0;
    std::vector<Keyframe> keyframes;
    std::vector<Segment> segments;  ///< keyframes.size() - 1 of them
    std::vector<LodMerge> lod;
    std::optional<Fisheye> fisheye;
    Tracks tracks;  ///< camera, clipping and captions beside the TF track (tracks.h)
};

/// The TF track's key times (seconds): keyframe 0 at 0, then each previous key's time plus its
/// hold plus its segment's frames / fps (the frame at a key shows for 1 / fps plus the hold).
std::vector<double> keyTimes(const Animation& animation);
/// Where the animation ends: the last key's time plus its hold plus its frame's 1 / fps, the
/// length of the exported video (the sum of frameDurations, which the fisheye keeps). Keys of
/// the other tracks lie in [0, end].
double animationEnd(const Animation& animation);

/// Sets the angles of every camera given as a named view from `volume`'s patient frame
/// (zoom and projection as written): the project's, the keyframes' and the camera track's keys
/// (and the keys that continue one of them). Returns the fallback notice when a view was resolved
/// on a volume without a frame (empty otherwise). Does not throw.
std::string resolveNamedViews(Animation& animation, const Volume& volume);

/// Checks the structure: >= 2 keyframes, one segment per pair, frames in [1, kMaxSegmentFrames],
/// fps in [1, 240], holds in [0, 3600] s, positive size, lod runs of successive in-range indices
/// with one vote each in [0, 1] and no overlap, fisheye focus in range and distortion >= 0, and the
/// tracks (tracks.h validate: key times inside the animation, no two keys at one time). Throws
/// InputError "<what>: <field>: ...".
void validate(const Animation& animation, const std::string& what);

/// Reads a project. Relative paths (volume, TF files) are resolved against the project's folder;
/// TFs are loaded. Throws InputError naming the project and the field: missing or corrupt file,
/// a version newer than kProjectVersion ("made by a newer tfstudio"), a missing TF file, and
/// whatever validate() rejects.
Animation loadProject(const std::filesystem::path& path);
/// Parses project JSON text; `folder` resolves relative paths. Throws as loadProject.
Animation parseProject(const std::string& json, const std::filesystem::path& folder,
                       const std::string& what);
/// Serialises as version 2; paths are written relative to `folder` (TFs without a path inline).
std::string serializeProject(const Animation& animation, const std::filesystem::path& folder);
/// Validates, then writes atomically. Throws InputError (invalid, or not writable).
void saveProject(const std::filesystem::path& path, const Animation& animation);

}  // namespace tfs::timeline
