#pragma once
// The zoom in/out of paper 7.2.2: Sarkar & Brown's graphical fisheye applied to the timeline.
// A frame at normalised distance x from the focus is magnified by G'(x) = (d + 1) / (d x + 1)^2,
// the derivative of the fisheye map G(x) = (d + 1) x / (d x + 1).
#include <vector>

namespace tfs::timeline {

/// Per-frame display durations: base[j] * G'(|pos[j] - focus| / maxDistance), rescaled so that
/// they sum to `total` (pass the sum of `base` to keep the duration). d = 0 leaves the base
/// shares. Throws InputError when the sizes differ, d < 0, total <= 0 or a base is <= 0.
std::vector<double> fisheyeDurations(const std::vector<double>& base,
                                     const std::vector<double>& positions, double focus,
                                     double distortion, double total);

}  // namespace tfs::timeline
