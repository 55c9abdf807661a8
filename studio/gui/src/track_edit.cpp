#include "track_edit.h"

#include <algorithm>
#include <cmath>

namespace tfs::gui {
namespace {

// Calls f with the track's key vector (CameraKey, ClippingKey or CaptionKey).
template <typename Tracks, typename F>
decltype(auto) withTrack(Tracks& tracks, TrackKind kind, F&& f) {
    switch (kind) {
        case TrackKind::Camera:
            return f(tracks.camera);
        case TrackKind::Clipping:
            return f(tracks.clipping);
        case TrackKind::Captions:
            break;
    }
    return f(tracks.captions);
}

// The track a key belongs on, by the key's type.
std::vector<timeline::CameraKey>& keysOf(timeline::Tracks& t, const timeline::CameraKey&) {
    return t.camera;
}
std::vector<timeline::ClippingKey>& keysOf(timeline::Tracks& t, const timeline::ClippingKey&) {
    return t.clipping;
}
std::vector<timeline::CaptionKey>& keysOf(timeline::Tracks& t, const timeline::CaptionKey&) {
    return t.captions;
}

bool sameShape(const Clipping& a, const Clipping& b) {
    return a.box.has_value() == b.box.has_value() && a.planes.size() == b.planes.size();
}

}  // namespace

int keyCount(const timeline::Tracks& tracks, TrackKind kind) {
    return withTrack(tracks, kind, [](const auto& keys) { return int(keys.size()); });
}

double keyTime(const timeline::Tracks& tracks, TrackKind kind, int index) {
    return withTrack(tracks, kind, [index](const auto& keys) { return keys.at(index).time; });
}

AnyTrackKey keyAt(const timeline::Tracks& tracks, TrackKind kind, int index) {
    return withTrack(tracks, kind,
                     [index](const auto& keys) { return AnyTrackKey(keys.at(index)); });
}

TrackKind kindOf(const AnyTrackKey& key) {
    return key.index() == 0   ? TrackKind::Camera
           : key.index() == 1 ? TrackKind::Clipping
                              : TrackKind::Captions;
}

double clampKeyTime(const timeline::Tracks& tracks, TrackKind kind, int index, double t,
                    double end) {
    return withTrack(tracks, kind, [&](const auto& keys) {
        double lo = 0.0, hi = std::max(0.0, end);
        if (index > 0) lo = keys[index - 1].time + kMinKeyGap;
        if (index + 1 < int(keys.size())) hi = keys[index + 1].time - kMinKeyGap;
        if (hi < lo) return keys.at(index).time;  // no room: the key stays where it is
        return std::clamp(t, lo, hi);
    });
}

double moveKey(timeline::Tracks& tracks, TrackKind kind, int index, double t, double end) {
    const double to = clampKeyTime(tracks, kind, index, t, end);
    withTrack(tracks, kind, [&](auto& keys) { keys.at(index).time = to; });
    return to;
}

void removeKey(timeline::Tracks& tracks, TrackKind kind, int index) {
    withTrack(tracks, kind, [index](auto& keys) {
        if (index >= 0 && index < int(keys.size())) keys.erase(keys.begin() + index);
    });
}

int insertKey(timeline::Tracks& tracks, AnyTrackKey key, double t, double end, bool replace,
              std::string& why) {
    if (!(t >= 0.0 && t <= end + 1e-9)) {
        why = "the time lies outside the animation (0 to its end)";
        return -1;
    }
    if (const auto* clip = std::get_if<timeline::ClippingKey>(&key))
        if (!tracks.clipping.empty() &&
            !sameShape(clip->clipping, tracks.clipping.front().clipping)) {
            why = "the clipping track's keys all need the same crop box and plane count";
            return -1;
        }
    return std::visit(
        [&](auto& k) -> int {
            k.time = t;
            auto& keys = keysOf(tracks, k);
            auto at = std::lower_bound(keys.begin(), keys.end(), t - kMinKeyGap + 1e-12,
                                       [](const auto& a, double x) { return a.time < x; });
            if (at != keys.end() && std::abs(at->time - t) < kMinKeyGap) {
                if (!replace) {
                    why = "a key of this track is already at that time";
                    return -1;
                }
                *at = k;
                return int(at - keys.begin());
            }
            const int index = int(at - keys.begin());  // before insert() invalidates `at`
            keys.insert(at, k);
            return index;
        },
        key);
}

std::vector<timeline::Segment> moveTfKey(std::vector<timeline::Segment> segments,
                                         const std::vector<double>& starts, double fps, int index,
                                         double t) {
    if (index < 1 || index > int(segments.size()) || index > int(starts.size()) || !(fps > 0))
        return segments;
    timeline::Segment& before = segments[index - 1];
    const bool last = index == int(segments.size());
    // The frames the two segments share, each keeping 1 to kMaxSegmentFrames; a last key's
    // segment alone may grow to that limit.
    constexpr int kMax = timeline::kMaxSegmentFrames;
    const int shared = last ? 0 : before.frames + segments[index].frames;
    const int lo = last ? 1 : std::max(1, shared - kMax),
              hi = last ? kMax : std::min(kMax, shared - 1);
    const double wanted = std::round((t - starts[index - 1]) * fps);
    const int frames = int(std::clamp(wanted, double(lo), double(std::max(lo, hi))));
    if (!last) segments[index].frames = shared - frames;
    before.frames = frames;
    return segments;
}

}  // namespace tfs::gui
