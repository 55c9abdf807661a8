#pragma once
// Edits of the camera, clipping and caption tracks as plain functions on timeline::Tracks (and
// of the segments, for a TF key moved in time): the track view and the key buttons change a
// copy and hand it to the timeline as one undo step.
// Every function keeps a track's keys strictly ordered in time (timeline::validate refuses two
// keys at one time).
#include <string>
#include <variant>
#include <vector>

#include "tfs/timeline/project.h"
#include "tfs/timeline/tracks.h"

namespace tfs::gui {

enum class TrackKind { Camera, Clipping, Captions };

/// One key of any track (the clipboard of the track view).
using AnyTrackKey = std::variant<timeline::CameraKey, timeline::ClippingKey, timeline::CaptionKey>;

/// The closest two keys of one track may come (seconds): far below a frame at 240 fps.
inline constexpr double kMinKeyGap = 1e-3;

[[nodiscard]] int keyCount(const timeline::Tracks& tracks, TrackKind kind);
[[nodiscard]] double keyTime(const timeline::Tracks& tracks, TrackKind kind, int index);
[[nodiscard]] AnyTrackKey keyAt(const timeline::Tracks& tracks, TrackKind kind, int index);
[[nodiscard]] TrackKind kindOf(const AnyTrackKey& key);

/// The time nearest `t` key `index` may move to: within [0, end] and at least kMinKeyGap from
/// its neighbours, so moving never reorders the track.
[[nodiscard]] double clampKeyTime(const timeline::Tracks& tracks, TrackKind kind, int index,
                                  double t, double end);
/// Moves key `index` to clampKeyTime(t); returns the time it got.
double moveKey(timeline::Tracks& tracks, TrackKind kind, int index, double t, double end);
void removeKey(timeline::Tracks& tracks, TrackKind kind, int index);

/// Puts `key` at time t on its track, in order. A key already within kMinKeyGap of t is replaced
/// when `replace`, else nothing changes. Returns the key's index, or -1 with `why` set when t
/// lies outside [0, end], the time is taken, or a clipping key's shape (box or not, plane count)
/// differs from the track's (the track could not interpolate it).
int insertKey(timeline::Tracks& tracks, AnyTrackKey key, double t, double end, bool replace,
              std::string& why);

/// The segments after TF key `index` (1 .. segments) is moved to time t (seconds). The segment
/// before the key takes the whole frames that end nearest t (at least 1); the segment after it,
/// if any, gives them up so that the next key stays where it is (keeping at least 1), so the
/// key stops short of its neighbours; a last key moves the end. `starts[k]`: when segment k
/// starts (its key's time plus its hold). Other segments and every method and easing stay.
[[nodiscard]] std::vector<timeline::Segment> moveTfKey(std::vector<timeline::Segment> segments,
                                                       const std::vector<double>& starts,
                                                       double fps, int index, double t);

}  // namespace tfs::gui
