#pragma once
// Overlays for clinical viewing, drawn on a rendered image: the patient direction at each edge
// (orientation marker), a scale bar in mm (orthographic views only) and lines of text the caller
// chose to burn in (patient fields, only on request). Directions follow from the camera and the
// volume's patient frame (Volume::axes, LPS), so they are right for any camera, oblique and
// moving ones included. Convention (docs/user-guide.md): the letters name where the patient's
// side lies in the image as rendered; an anterior view shows the patient's right (R) on the
// image's left, as when facing the patient.
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/core/image.h"
#include "tfs/core/volume.h"
#include "tfs/text/font.h"

namespace tfs {

/// What lies towards each edge of the image. Patient letters (L R A P S I), the strongest first
/// and a second or third only for a component of at least sin(22.5 deg) (so "LA" between left
/// and anterior, like the eight points of a compass); for a volume without a patient frame the
/// volume's axes instead ("+X", "-Y+Z", ...).
struct EdgeLabels {
    std::string left, right, top, bottom;
    bool patientFrame = true;  ///< false: the labels name volume axes
};
/// Does not throw for a valid camera; throws InputError (makeFrame) for a bad one.
EdgeLabels edgeLabels(const Volume& volume, const Camera& camera);

/// The millimetres one pixel spans on the view plane of an orthographic camera, for an image
/// `height` pixels tall (pixels are square; the height fits the view). Throws InputError for a
/// perspective camera (its scale varies with depth), a bad camera or height < 1.
double millimetresPerPixel(const Volume& volume, const Camera& camera, int height);

struct ScaleBar {
    double millimetres = 0;  ///< a round length: 1, 2 or 5 x 10^k mm
    double pixels = 0;       ///< millimetres / millimetresPerPixel (drawn rounded)
};
/// The longest round length that spans at most a quarter of the image's width; nothing for a
/// perspective camera. Throws as millimetresPerPixel for a bad camera or size.
std::optional<ScaleBar> scaleBar(const Volume& volume, const Camera& camera, int width, int height);

struct Annotations {
    bool orientationMarker = false;
    bool scaleBar = false;
    std::vector<std::string> burnIn;  ///< lines drawn at the top left, in order
    int bottomMargin = 0;             ///< rows at the bottom left free (captions, progress bar)

    [[nodiscard]] bool any() const { return orientationMarker || scaleBar || !burnIn.empty(); }
};

/// The one-line notices for drawing `annotations` on views of `volume` from `cameras` (the
/// frames of a video): the letters name volume axes when there is no patient frame; the scale
/// bar is left out of perspective views. Empty when there is nothing to say. Does not throw.
std::vector<std::string> annotationNotices(const Volume& volume, const std::vector<Camera>& cameras,
                                           const Annotations& annotations);

/// The font height annotations use on an image of this size.
int annotationFontHeight(int width, int height);

/// Draws the annotations asked for: white with a dark outline, legible on any background.
/// Throws InputError for a bad camera.
void drawAnnotations(Image& image, const Volume& volume, const Camera& camera,
                     const Annotations& annotations, const text::Font& font);

}  // namespace tfs
