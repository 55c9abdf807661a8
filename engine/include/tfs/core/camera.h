#pragma once
// Camera around the volume centre with VTK's conventions: at azimuth = elevation = 0 the camera
// looks down -Z with +Y up; azimuth turns about the view-up axis, then elevation about the
// camera's right axis (VTK's Azimuth() then Elevation() then OrthogonalizeViewUp()).
#include <array>

namespace tfs {

enum class Projection { Orthographic, Perspective };

struct Camera {
    double azimuth = 0.0;    ///< degrees
    double elevation = 0.0;  ///< degrees
    double roll = 0.0;       ///< degrees about the view direction
    double zoom = 1.0;       ///< > 1 magnifies; 1 fits the volume's bounding sphere
    Projection projection = Projection::Orthographic;
    double viewAngle = 30.0;  ///< degrees, perspective only (VTK's default)
    /// A pan: the view moves along its own right and up axes by these fractions of the volume's
    /// bounding radius (the volume then sits off the image's centre; rotations still turn about
    /// the volume's centre).
    double panX = 0.0, panY = 0.0;

    friend bool operator==(const Camera&, const Camera&) = default;
};

/// The camera's frame in world space (mm), for a volume whose bounding sphere has the given
/// centre and radius.
struct CameraFrame {
    std::array<double, 3> position;   ///< eye (perspective) or centre of the view plane
    std::array<double, 3> direction;  ///< unit vector the camera looks along
    std::array<double, 3> up;         ///< unit, orthogonal to direction
    std::array<double, 3> right;      ///< unit, direction x up
    double halfHeight;  ///< orthographic: half the view height in mm; perspective: tan(angle/2)
    Projection projection;
};

/// Throws InputError when zoom <= 0 or any angle is not finite.
CameraFrame makeFrame(const Camera& camera, const std::array<double, 3>& centre, double radius);

}  // namespace tfs
