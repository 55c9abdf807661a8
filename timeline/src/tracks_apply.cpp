// Applying the camera and clipping tracks to a tweened sequence: every frame gets its time on
// the animation's axis, its view from the tracks, and a fresh image where the view changed.
#include <cmath>

#include "tfs/timeline/tracks.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {
namespace {

bool sameCamera(const Camera& a, const Camera& b) { return a == b; }

}  // namespace

void applyTracks(const PreparedVolume& volume, const Animation& a, Sequence& seq) {
    const std::vector<double> times = keyTimes(a);
    auto timeOf = [&](const Frame& f) {
        const std::size_t s = static_cast<std::size_t>(f.segment);
        if (f.keyframe && f.step == 0) return times.at(s);
        return times.at(s) + a.keyframes.at(s).hold + f.step / a.fps;
    };
    for (Frame& f : seq.frames) f.time = timeOf(f);
    if (!a.tracks.animatesView()) return;

    // Holds become frames, so the camera and the cut keep moving while the TF stands.
    std::vector<Frame> frames;
    std::size_t key = 0;
    for (const Frame& f : seq.frames) {
        frames.push_back(f);
        if (!f.keyframe) continue;
        const double hold = key < a.keyframes.size() ? a.keyframes[key].hold : 0.0;
        ++key;
        const int extra = static_cast<int>(std::lround(hold * a.fps));
        for (int i = 1; i <= extra; ++i) {
            Frame h = f;
            h.keyframe = false;
            h.note = "hold";
            h.time = f.time + i / a.fps;
            frames.push_back(std::move(h));
        }
    }
    seq.frames = std::move(frames);
    seq.holdsExpanded = true;

    const RenderSettings base = renderSettings(a);
    for (Frame& f : seq.frames) {
        const Camera camera =
            a.tracks.camera.empty() ? f.camera : cameraAt(a.tracks.camera, f.time);
        const Clipping clipping = clippingAt(a.tracks.clipping, f.time);
        if (sameCamera(camera, f.camera) && !clipping.active() && !f.image.empty()) continue;
        f.camera = camera;
        f.clipping = clipping;
        RenderSettings s = base;
        s.clipping = clipping;
        f.image = tfs::render(volume, f.tf, f.camera, s);
    }
}

}  // namespace tfs::timeline
