#include "tfs/core/views.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "tfs/core/error.h"
#include "tfs/core/vec3.h"

namespace tfs {
namespace {

using Vec = Vec3;

constexpr double kDegrees = 180.0 / std::numbers::pi;

// A patient-frame (LPS) vector in the volume's voxel frame: its components along each axis.
Vec toVolumeFrame(const Volume& volume, const Vec& lps) {
    return normalised(
        {dot(lps, volume.axes[0]), dot(lps, volume.axes[1]), dot(lps, volume.axes[2])});
}

}  // namespace

const char* toString(NamedView view) {
    switch (view) {
        case NamedView::Anterior:
            return "anterior";
        case NamedView::Posterior:
            return "posterior";
        case NamedView::Left:
            return "left";
        case NamedView::Right:
            return "right";
        case NamedView::Superior:
            return "superior";
        case NamedView::Inferior:
            return "inferior";
    }
    return "anterior";
}

NamedView parseNamedView(const std::string& name) {
    std::string n = name;
    std::transform(n.begin(), n.end(), n.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (NamedView v : {NamedView::Anterior, NamedView::Posterior, NamedView::Left,
                        NamedView::Right, NamedView::Superior, NamedView::Inferior}) {
        const std::string full = toString(v);
        if (n == full || n == full.substr(0, 1)) return v;
    }
    throw InputError("unknown view '" + name +
                     "' (expected anterior, posterior, left, right, superior or inferior)");
}

Camera cameraFromDirections(const Vec& toEyeIn, const Vec& upIn, const Camera& base) {
    const Vec toEye = normalised(toEyeIn);
    // makeFrame: toEye = (sin az cos el, sin el, cos az cos el).
    Camera c = base;
    c.elevation = std::asin(std::clamp(toEye[1], -1.0, 1.0)) * kDegrees;
    c.azimuth = std::abs(toEye[1]) > 1.0 - 1e-12 ? 0.0 : std::atan2(toEye[0], toEye[2]) * kDegrees;
    c.roll = 0.0;
    const Vec centre{0, 0, 0};
    const CameraFrame f = makeFrame(c, centre, 1.0);
    // The wanted up, made orthogonal to the view direction.
    const double along = dot(upIn, f.direction);
    const Vec up = normalised({upIn[0] - along * f.direction[0], upIn[1] - along * f.direction[1],
                               upIn[2] - along * f.direction[2]});
    // makeFrame turns the up vector by -roll about the view direction.
    const double angle = std::atan2(dot(cross(f.up, up), f.direction), dot(f.up, up));
    c.roll = -angle * kDegrees;
    return c;
}

Camera viewCamera(const Volume& volume, NamedView view, const Camera& base) {
    // Where the eye lies, and which way is up, in LPS.
    Vec eye{0, -1, 0}, up{0, 0, 1};
    switch (view) {
        case NamedView::Anterior:
            eye = {0, -1, 0};
            break;
        case NamedView::Posterior:
            eye = {0, 1, 0};
            break;
        case NamedView::Left:
            eye = {1, 0, 0};
            break;
        case NamedView::Right:
            eye = {-1, 0, 0};
            break;
        case NamedView::Superior:
            eye = {0, 0, 1};
            up = {0, -1, 0};
            break;
        case NamedView::Inferior:
            eye = {0, 0, -1};
            up = {0, -1, 0};
            break;
    }
    return cameraFromDirections(toVolumeFrame(volume, eye), toVolumeFrame(volume, up), base);
}

Vec superiorAxis(const Volume& volume) { return toVolumeFrame(volume, {0, 0, 1}); }

PatientAngles patientAngles(const Volume& volume, const Camera& camera) {
    const CameraFrame f = makeFrame(camera, {0, 0, 0}, 1.0);
    // The eye's direction back in LPS: the sum over voxel axes of its components.
    Vec eye{0, 0, 0};
    for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) eye[c] -= f.direction[a] * volume.axes[a][c];
    eye = normalised(eye);
    PatientAngles angles;
    angles.elevation = std::asin(std::clamp(eye[2], -1.0, 1.0)) * kDegrees;
    // Anterior is -y in LPS, the patient's left +x.
    angles.azimuth =
        std::hypot(eye[0], eye[1]) < 1e-9 ? 0.0 : std::atan2(eye[0], -eye[1]) * kDegrees;
    return angles;
}

Camera uprightCamera(const Volume& volume, const Vec& toEye, const Camera& base) {
    const Vec superior = superiorAxis(volume);
    const Vec eye = normalised(toEye);
    const bool alongAxis = std::abs(dot(eye, superior)) > 1.0 - 1e-9;
    return cameraFromDirections(eye, alongAxis ? toVolumeFrame(volume, {0, -1, 0}) : superior,
                                base);
}

std::string viewFrameNotice(const Volume& volume) {
    if (volume.orientationKnown) return {};
    return volume.source +
           ": no patient orientation in the file; views take the volume axes as left, "
           "posterior, superior";
}

}  // namespace tfs
