#pragma once
// The six standard views of the patient (anterior, posterior, left, right, superior, inferior)
// as cameras, from the volume's patient frame (Volume::axes, DICOM LPS). Anterior, posterior,
// left and right views keep the head (superior) up; superior and inferior views keep the face
// (anterior) up. A volume without a known frame is taken as if its axes were L, P, S.
#include <array>
#include <string>

#include "tfs/core/camera.h"
#include "tfs/core/volume.h"

namespace tfs {

enum class NamedView { Anterior, Posterior, Left, Right, Superior, Inferior };

/// "anterior", "posterior", "left", "right", "superior", "inferior".
const char* toString(NamedView view);
/// Parses one of the names above (case-insensitive; also A, P, L, R, S, I).
/// Throws InputError listing the names on anything else.
NamedView parseNamedView(const std::string& name);

/// The camera showing `volume` from the named side of the patient. Zoom, projection and view
/// angle are taken from `base`; azimuth, elevation and roll are set. Does not throw.
Camera viewCamera(const Volume& volume, NamedView view, const Camera& base = {});

/// The camera (VTK azimuth/elevation/roll, see camera.h) whose eye lies along `toEye` from the
/// focal point with `up` as view-up, both in the renderer's frame (the volume's voxel axes).
/// `up` need not be orthogonal to `toEye`, only not parallel. Other fields come from `base`.
/// Does not throw.
Camera cameraFromDirections(const std::array<double, 3>& toEye, const std::array<double, 3>& up,
                            const Camera& base = {});

/// The patient's superior direction in the renderer's frame (unit): the axis a turntable turns
/// about so the head stays upright.
std::array<double, 3> superiorAxis(const Volume& volume);

/// Where a camera looks from, in the patient frame: azimuth about the superior axis from the
/// anterior side (0) toward the patient's left (90; -90 is right, 180 posterior), elevation
/// above the axial plane (90 looks down from superior). These are the angles the studio and the
/// CLI report for a view; Camera's own angles are VTK's, about the renderer's Y axis.
struct PatientAngles {
    double azimuth = 0.0;
    double elevation = 0.0;
};
PatientAngles patientAngles(const Volume& volume, const Camera& camera);

/// The camera looking from `toEye` (renderer frame) with the head up, or, looking straight
/// along the superior axis, with the face up (as the superior and inferior views).
/// Other fields come from `base`. Does not throw on a non-zero `toEye`.
Camera uprightCamera(const Volume& volume, const std::array<double, 3>& toEye,
                     const Camera& base = {});

/// The one-line notice for views of a volume without a patient frame (empty when it has one).
std::string viewFrameNotice(const Volume& volume);

}  // namespace tfs
