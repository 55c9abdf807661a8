#pragma once
// Clipping: an axis-aligned crop box and up to 6 half-space planes in the volume's world frame
// (mm, the frame of Volume::origin and spacing), applied to every ray's parametric interval
// before sampling, so the direct and the cached paths see the same clipped samples. With `cap`
// the first sample behind a cut is shaded with the cut's normal (a lit cut surface).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/volume.h"

namespace tfs {

/// Keeps the points x with normal . x >= d (the normal points into the kept half).
struct ClipPlane {
    std::array<double, 3> normal{0.0, 0.0, 1.0};  ///< unit once validated by makePlane
    double d = 0.0;                               ///< mm along the (unit) normal
    friend bool operator==(const ClipPlane&, const ClipPlane&) = default;
};

/// Keeps x0 <= x <= x1, y0 <= y <= y1, z0 <= z <= z1 (mm), VTK's cropping-region planes.
struct CropBox {
    std::array<double, 6> bounds{0, 0, 0, 0, 0, 0};  ///< x0, x1, y0, y1, z0, z1
    friend bool operator==(const CropBox&, const CropBox&) = default;
};

inline constexpr int kMaxClipPlanes = 6;

struct Clipping {
    std::optional<CropBox> box;
    std::vector<ClipPlane> planes;  ///< at most kMaxClipPlanes
    bool cap = false;               ///< shade the first sample behind a cut with the cut's normal

    [[nodiscard]] bool active() const { return box.has_value() || !planes.empty(); }
    friend bool operator==(const Clipping&, const Clipping&) = default;
};

/// A plane from a possibly unnormalised normal: normal and d are divided by |normal|. Throws
/// InputError (prefixed with `what`) for a zero or non-finite normal or a non-finite d.
ClipPlane makePlane(const std::array<double, 3>& normal, double d, const std::string& what);

/// Clipping from plain numbers: an optional crop box (x0, x1, y0, y1, z0, z1) and planes
/// (nx, ny, nz, d) through makePlane. Throws InputError "<what>: ..." for more than
/// kMaxClipPlanes planes, a bad plane, non-finite or inverted bounds (the volume is checked
/// later, by validate).
Clipping makeClipping(const std::optional<std::array<double, 6>>& crop,
                      const std::vector<std::array<double, 4>>& planes, bool cap,
                      const std::string& what);

/// Checks the clipping against the volume: finite unit normals, at most kMaxClipPlanes planes,
/// a box with x0 < x1 (each axis) that overlaps the volume's bounds (origin to origin +
/// extent). Throws InputError "<what>: ..." naming the problem.
void validate(const Clipping& clipping, const Volume& volume, const std::string& what);

/// The interval [t0, t1] of the ray o + t d (d unit) narrowed to the kept region. Returns false
/// when nothing is left. When a box face or a plane moved t0, `entryNormal` (optional) receives
/// that cut's unit normal and `cut` is set; otherwise `cut` is false.
bool clipInterval(const Clipping& clipping, const std::array<double, 3>& o,
                  const std::array<double, 3>& d, double& t0, double& t1, bool& cut,
                  std::array<double, 3>* entryNormal = nullptr);

/// True when the point lies in the kept region.
bool keeps(const Clipping& clipping, const std::array<double, 3>& point);

/// Linear interpolation of two clippings of the same shape (both or neither with a box, the
/// same plane count): bounds lerped, each plane's normal lerped and renormalised, d lerped.
/// `cap` is a's. Throws InputError when the shapes differ or two paired normals are opposite.
Clipping lerp(const Clipping& a, const Clipping& b, double t);

/// A canonical text of the clipping for cache keys; empty when nothing is clipped (so keys
/// made before clipping existed stay valid).
std::string clippingText(const Clipping& clipping);

}  // namespace tfs
