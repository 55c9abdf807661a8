#pragma once
// Interpolation shared by direct TF evaluation and the LUT builder, so both give bit-identical
// answers for the same sample position.

namespace tfs::detail {

/// Position of x within [x0, x1] as 0..1; callers guarantee x0 <= x < x1.
inline double segmentParameter(double x0, double x1, double x) { return (x - x0) / (x1 - x0); }

inline double lerp(double a, double b, double t) { return a + (b - a) * t; }

}  // namespace tfs::detail
