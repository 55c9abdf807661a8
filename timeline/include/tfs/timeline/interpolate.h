#pragma once
// Linear TF interpolation (the baseline the paper compares against), easing curves and camera
// interpolation. Control points are resampled onto a common grid first, so TFs with different
// point counts interpolate point for point.
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/tf/transfer_function.h"
#include "tfs/timeline/project.h"

namespace tfs::timeline {

/// Maps t in [0, 1] through the easing curve (monotone, 0 -> 0, 1 -> 1).
double ease(Easing easing, double t);

/// The sorted, de-duplicated union of both lists' x positions.
std::vector<double> unionGrid(const std::vector<double>& a, const std::vector<double>& b);

/// (1 - t) a + t b on the union of both TFs' colour and opacity positions.
TransferFunction1D lerp(const TransferFunction1D& a, const TransferFunction1D& b, double t);
/// Widget by widget when both have the same widget count; otherwise a's widgets fading out
/// (opacity * (1 - t)) beside b's fading in (opacity * t).
TransferFunction2D lerp(const TransferFunction2D& a, const TransferFunction2D& b, double t);
/// Throws InputError when one is 1D and the other 2D.
TransferFunction lerp(const TransferFunction& a, const TransferFunction& b, double t);

/// Orbit interpolation: angles along the shorter way round, zoom geometrically.
Camera lerp(const Camera& a, const Camera& b, double t);

}  // namespace tfs::timeline
