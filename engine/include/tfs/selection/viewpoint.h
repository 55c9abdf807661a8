#pragma once
// Good-viewpoint search by viewpoint entropy (Bordoloi & Shen 2005; paper 4.6 lets the common
// camera of a multi-view edit be chosen automatically). The TF classifies the volume into a
// coarse grid of opacities; for each candidate view on a Fibonacci sphere a sweep along the view
// direction gives every coarse voxel's transmittance T_j from the camera. With importance w_j
// (the voxel's opacity, times its membership in the selected features when there are any), the
// visible share p_j = w_j T_j / sum_i w_i T_i and the score is the entropy -sum p_j log p_j
// divided by log(number of voxels with w_j > 0): 1 when every important voxel is equally
// visible, lower when some hide others. The best view maximises it. Views are orthographic
// (the score depends on the direction only).
#include <array>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/core/image.h"
#include "tfs/core/views.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/lut.h"

namespace tfs {

struct ViewpointOptions {
    int candidates = 64;  ///< views on the whole sphere, >= 1
    int gridSize = 48;    ///< voxels along the coarse grid's longest axis, 4..256
    double zoom = 1.0;    ///< copied into the returned cameras
    /// The LUT's domain (valueBins, gradientBins) and opacityUnitDistance, as for rendering; the
    /// features' masks are evaluated at their own size with these settings otherwise. What the
    /// clipping cuts away neither counts nor hides anything, as in the views it leaves.
    RenderSettings settings;
};

struct ViewScore {
    Camera camera;       ///< upright: the patient's head up (face up looking along it)
    PatientAngles view;  ///< where `camera` looks from, in the patient frame
    double score = 0.0;  ///< normalised viewpoint entropy, 0..1
};

struct ViewpointResult {
    std::vector<ViewScore> ranked;  ///< every candidate, best first
    [[nodiscard]] const ViewScore& best() const { return ranked.front(); }
};

/// A feature the user selected: the pixels of `mask` in the view from `camera`.
struct SelectedFeature {
    Camera camera;
    Mask mask;
};

/// `count` cameras spread evenly over the sphere (Fibonacci lattice), elevation -90..90,
/// azimuth -180..180. Throws InputError when count < 1.
std::vector<Camera> sphereCandidates(int count, double zoom = 1.0);

/// The camera whose position lies along `towardCamera` from the volume centre (so it looks along
/// -towardCamera). Straight up or down, azimuth is 0. Throws InputError on a zero vector.
Camera cameraFromDirection(const std::array<double, 3>& towardCamera, double zoom = 1.0);

/// Ranks the candidate views of the whole TF (candidates as sphereCandidates, turned upright
/// for the volume's patient frame). Throws InputError on bad options (clipping as validate()
/// checks it) or when the TF leaves the (clipped) volume fully transparent, Error when the LUT's
/// domain differs from the volume's for these settings.
ViewpointResult findBestViewpoint(const PreparedVolume& volume, const Lut& lut,
                                  const ViewpointOptions& options = {});

/// Ranks them for the selected features only: the important voxels are those the user saw in a
/// feature's mask (w_j scaled by the voxel's transmittance from the feature's camera where it
/// projects into the mask; 0 elsewhere), so a feature is a place, not just a range of values;
/// every voxel still occludes. Throws InputError as above, on an empty feature list or mask, a
/// bad feature camera, or a feature that shows nothing visible.
ViewpointResult findBestViewpoint(const PreparedVolume& volume, const Lut& lut,
                                  const std::vector<SelectedFeature>& features,
                                  const ViewpointOptions& options = {});

/// The first `count` ranked views rendered at tile x tile pixels in a grid of `columns`, best
/// first (left to right, top to bottom), each labelled with its rank and score.
/// Throws InputError on tile, count or columns < 1.
Image viewpointSheet(const PreparedVolume& volume, const Lut& lut, const ViewpointResult& result,
                     int count, int tile, int columns, const RenderSettings& settings);

}  // namespace tfs
