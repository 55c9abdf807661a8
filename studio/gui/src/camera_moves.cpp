#include "camera_moves.h"

#include <algorithm>
#include <exception>

#include "tfs/timeline/project.h"
#include "track_edit.h"

namespace tfs::gui {
namespace {

// Replaces the camera keys in [t0, t1] by `move` (two keys at t0 and t1).
bool place(timeline::Tracks& tracks, std::vector<timeline::CameraKey> move, double t0, double t1,
           std::string& why) {
    timeline::Tracks out = tracks;
    auto& keys = out.camera;
    keys.erase(std::remove_if(keys.begin(), keys.end(),
                              [&](const timeline::CameraKey& k) {
                                  return k.time > t0 - kMinKeyGap && k.time < t1 + kMinKeyGap;
                              }),
               keys.end());
    for (auto& key : move)
        if (insertKey(out, key, key.time, t1, true, why) < 0) return false;
    tracks = std::move(out);
    return true;
}

bool longEnough(double t0, double t1, std::string& why) {
    if (t1 - t0 >= kMinKeyGap) return true;
    why = "no time left after the playhead: move it back to leave time for the move";
    return false;
}

}  // namespace

bool addTurntable(timeline::Tracks& tracks, const Camera& start, const std::array<double, 3>& axis,
                  double t0, double t1, std::string& why, double degrees) {
    if (!longEnough(t0, t1, why)) return false;
    try {
        return place(tracks, timeline::turntable(start, axis, t0, t1, degrees), t0, t1, why);
    } catch (const std::exception& e) {
        why = e.what();
        return false;
    }
}

bool addOrbit(timeline::Tracks& tracks, const Camera& from, const Camera& to, double t0, double t1,
              std::string& why) {
    if (!longEnough(t0, t1, why)) return false;
    try {
        return place(tracks, timeline::orbit(from, to, t0, t1, timeline::Easing::Smoothstep), t0,
                     t1, why);
    } catch (const std::exception& e) {
        why = e.what();
        return false;
    }
}

}  // namespace tfs::gui
