#pragma once
// The animation's tracks beside the TF track (Inviwo's Animation -> Track -> Keyframe): camera,
// clipping and captions, each a list of keys on the animation's time axis (seconds). A key's
// easing shapes the stretch from it to the next key. The TF track is the animation's keyframes
// and segments (project.h); its key times follow from the segments' frames, the fps and holds
// (keyTimes). Tracks are sampled at every frame's time (applyTracks).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/core/views.h"
#include "tfs/render/clipping.h"

namespace tfs::timeline {

enum class Easing;

/// A full turn (or any angle) about an axis through the volume centre (world axes).
struct Turntable {
    std::array<double, 3> axis{0.0, 1.0, 0.0};  ///< unit once validated
    double degrees = 360.0;
};

struct CameraKey {
    double time = 0;  ///< seconds
    Camera camera;
    Easing easing{};  ///< of the stretch to the next key
    /// The stretch to the next key turns this key's camera about the axis (the next key's
    /// camera is then this one turned by the full angle); otherwise it orbits (lerp).
    std::optional<Turntable> turntable;
    /// A named view (`"camera": {"view": "anterior", ...}`): the angles come from the volume's
    /// patient frame, set by resolveNamedViews (project.h) once the volume is loaded.
    std::optional<NamedView> view;
    /// The key gave no camera: it continues the previous key's (turned by its turntable) or,
    /// first, the project's; resolveNamedViews re-derives it after resolving views.
    bool continues = false;
};

struct ClippingKey {
    double time = 0;
    Clipping clipping;
    Easing easing{};
};

struct CaptionKey {
    double time = 0;      ///< seconds, when the caption appears
    double duration = 2;  ///< seconds it stays (fading in and out over 0.25 s each)
    std::string text;
};

struct Tracks {
    std::vector<CameraKey> camera;      ///< empty = the TF track's cameras
    std::vector<ClippingKey> clipping;  ///< empty = no clipping
    std::vector<CaptionKey> captions;   ///< empty = captions from the keyframes' labels

    [[nodiscard]] bool animatesView() const { return !camera.empty() || !clipping.empty(); }
};

/// A 360-degree (or `degrees`) turntable about `axis` from t0 to t1, starting at `start`: two
/// camera keys, the second holding the turned camera. Throws InputError for a zero axis or
/// t1 <= t0.
std::vector<CameraKey> turntable(const Camera& start, const std::array<double, 3>& axis, double t0,
                                 double t1, double degrees = 360.0);
/// An orbit from camera a at t0 to b at t1 (angles the short way round, zoom geometrically),
/// eased. Throws InputError for t1 <= t0.
std::vector<CameraKey> orbit(const Camera& a, const Camera& b, double t0, double t1, Easing easing);

/// The camera turned by `degrees` about `axis` (through the volume centre): the same view
/// frame rotated, as azimuth / elevation / roll; zoom and projection kept. Throws InputError
/// for a zero or non-finite axis.
Camera rotateCamera(const Camera& camera, const std::array<double, 3>& axis, double degrees);

/// The track at time t: before the first key its value, after the last the last key's; in
/// between the eased stretch (camera: orbit or turntable; clipping: lerp of box and planes).
Camera cameraAt(const std::vector<CameraKey>& keys, double t);
Clipping clippingAt(const std::vector<ClippingKey>& keys, double t);
/// The caption on screen at time t and its opacity (0 when none).
std::pair<std::string, double> captionAt(const std::vector<CaptionKey>& keys, double t);

/// Checks each track: key times finite and within [0, end], strictly increasing (two keys at
/// one time are an error), turntable axes non-zero, clipping keys of one shape (interpolable),
/// caption durations > 0. Throws InputError "<what>: tracks.<track>[i]...: ...".
void validate(const Tracks& tracks, double end, const std::string& what);

}  // namespace tfs::timeline
