#pragma once
// The few 3-vector operations the camera, the patient frame, DICOM geometry and the camera
// tracks share, in one place (they were four private copies).
#include <array>
#include <cmath>
#include <numbers>

namespace tfs {

using Vec3 = std::array<double, 3>;

constexpr double dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

constexpr Vec3 minus(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

inline double length(const Vec3& v) { return std::sqrt(dot(v, v)); }

/// v / |v|; a vector shorter than 1e-12 (no direction to keep) comes back unchanged.
inline Vec3 normalised(Vec3 v) {
    const double n = length(v);
    if (n > 1e-12)
        for (double& c : v) c /= n;
    return v;
}

/// v turned by `degrees` about the unit vector `axis`, right-handed (Rodrigues' formula).
inline Vec3 rotate(const Vec3& v, const Vec3& axis, double degrees) {
    const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
    const double d = dot(axis, v);
    const Vec3 x = cross(axis, v);
    return {v[0] * c + x[0] * s + axis[0] * d * (1 - c),
            v[1] * c + x[1] * s + axis[1] * d * (1 - c),
            v[2] * c + x[2] * s + axis[2] * d * (1 - c)};
}

}  // namespace tfs
