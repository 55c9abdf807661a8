#pragma once
// Synthetic volumes with known answers, made in code: the tests' known-answer cases and the
// metric validity suite's phantoms with known layers (tfs/edit/validity.h). Values are in
// arbitrary "HU-like" units, spacing 1 mm unless given; every surface is a one-voxel linear ramp,
// so edges are band-limited (no staircase) and gradients are well defined.
#include <array>
#include <string>
#include <vector>

#include "tfs/core/volume.h"

namespace tfs::phantom {

/// A solid sphere of `inside` in `outside`, radius in voxels, centred.
Volume sphere(int n, double radius, float inside = 1000.0f, float outside = 0.0f,
              std::array<double, 3> spacing = {1.0, 1.0, 1.0});

/// A spherical shell between radii r0 < r1 (voxels) of value `shell` in `outside`.
Volume shell(int n, double r0, double r1, float shell = 1000.0f, float outside = 0.0f);

/// Two materials side by side: a sphere of value a centred left (x < n/2) and a sphere of value b
/// centred right, background 0. Radius n/5 each.
Volume twoMaterial(int n, float a = 500.0f, float b = 1500.0f);

/// Nested: an outer shell of value `skin` (radius 0.4n..0.45n) around a solid core sphere of
/// value `bone` (radius 0.2n): like a head, the skin hides the bone.
Volume nestedShellCore(int n, float skin = 500.0f, float bone = 1500.0f);

/// A head-like phantom with structure in both layers: a shell of 500 (radius 0.38n..0.44n) with
/// three bumps on the side facing the default camera (+Z; it looks down -Z), filled with 1000,
/// around a core of 1500 (radius 0.26n) with two round cavities ("orbits") and a slot cut into
/// its front. The shell hides the core's features; the bumps and the cavities sit at different
/// places on screen, so each layer has contours of its own; no ramp of the core passes through
/// the shell's values.
Volume headLike(int n);

/// A fuzzy feature without contours beside a sharp one (the paper's bonsai failure, 8.4): a
/// Gaussian cloud of peak 800 (sigma 0.12n) centred left and a solid sphere of 1500 (radius
/// 0.15n) centred right, background 0.
Volume cloudAndSphere(int n);

/// Slabs along Z for analytic compositing: voxel layers k in [n/2, 3n/4) hold `front` (nearer the
/// default camera, which looks down -Z), [n/4, n/2) hold `back`, the rest 0; constant in x and y
/// and without ramps, so every orthographic ray down the Z axis crosses the same thicknesses.
Volume slabs(int n, float front = 500.0f, float back = 1500.0f);

/// Two rows of four spheres (radius n/10) in a background of 1000: the upper row (+Y, the top of
/// the default view) holds 400, 500, 600, 700 (material A), the lower row 1300, 1400, 1500, 1600
/// (material B). The boundary ramps of A stay below 1000 and those of B above, so a 1D TF can
/// separate the materials, and partly each row's spheres: similarities between 0 and 1 are
/// reachable.
Volume sphereRows(int n);

/// The phantoms by name (for specs and suites): "shell-core", "head-like", "two-material",
/// "cloud-sphere", "slabs", "sphere-rows". Throws InputError for an unknown name (listing the
/// known ones) or n outside [16, 256].
Volume makePhantom(const std::string& name, int n);
std::vector<std::string> phantomNames();

}  // namespace tfs::phantom
