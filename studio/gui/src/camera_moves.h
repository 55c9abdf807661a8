#pragma once
// Ready-made camera moves for the camera track, each one action: a 360-degree turntable about
// the volume's superior axis and an orbit to a named view, from the playhead to the end of the
// animation. They write the two keys timeline::turntable / timeline::orbit make (what a project
// file's `turntable` key and the CLI's export play), replacing the camera keys between them so
// that nothing interrupts the move.
#include <array>
#include <string>

#include "tfs/core/views.h"
#include "tfs/timeline/tracks.h"

namespace tfs::gui {

/// The camera track with a turn of `degrees` about `axis` from `start` at t0 to t1. Returns
/// false with `why` set (and `tracks` unchanged) when t1 - t0 is shorter than a key gap (the
/// playhead at the end) or the axis is zero.
bool addTurntable(timeline::Tracks& tracks, const Camera& start, const std::array<double, 3>& axis,
                  double t0, double t1, std::string& why, double degrees = 360.0);

/// The camera track with an eased orbit from `from` at t0 to `to` at t1. Returns false with
/// `why` set (and `tracks` unchanged) as addTurntable.
bool addOrbit(timeline::Tracks& tracks, const Camera& from, const Camera& to, double t0, double t1,
              std::string& why);

}  // namespace tfs::gui
