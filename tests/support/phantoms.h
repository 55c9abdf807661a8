#pragma once
// Small synthetic volumes with known answers, made in code for the tests.
#include <array>

#include "tfs/core/volume.h"

namespace tfs::test {

/// A solid sphere of `inside` in `outside`, radius in voxels, centred; smooth (1-voxel) edge.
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

/// Two rows of four spheres (radius n/10) in a background of 1000: the upper row (+Y, the top of
/// the default view) holds 400, 500, 600, 700 (material A), the lower row 1300, 1400, 1500, 1600
/// (material B). The boundary ramps of A stay below 1000 and those of B above, so a 1D TF can
/// separate the materials, and partly each row's spheres: similarities between 0 and 1 are
/// reachable.
Volume sphereRows(int n);

}  // namespace tfs::test
