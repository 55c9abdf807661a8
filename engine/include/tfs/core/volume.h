#pragma once
// A scalar volume in data units (HU for CT), with its voxel spacing. Voxels are stored as float
// so that every reader and the renderer share one representation whatever the file's type.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tfs {

/// Scalar type of the voxels as stored in the file (the data itself is converted to float).
enum class ScalarType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32, Float64 };

/// "uint8", "int16", ... (the NRRD spellings).
const char* toString(ScalarType type);
/// Parses "uint8", "int16", "uint16", "float32"/"float" ... Throws InputError on an unknown name.
ScalarType parseScalarType(const std::string& name);
/// Bytes per voxel of the type.
std::size_t byteSize(ScalarType type);

struct Volume {
    std::array<int, 3> dims{0, 0, 0};              ///< voxels along x (fastest), y, z
    std::array<double, 3> spacing{1.0, 1.0, 1.0};  ///< mm between voxel centres
    std::array<double, 3> origin{0.0, 0.0, 0.0};   ///< position of voxel (0,0,0), mm
    ScalarType sourceType = ScalarType::Float32;   ///< type in the file it was read from
    std::vector<float> data;                       ///< x fastest, then y, then z
    std::string source;                            ///< file or folder it was read from
    /// The patient-frame direction of each voxel axis (unit vectors in DICOM's LPS: +x towards
    /// the patient's left, +y posterior, +z superior): axes[a] is where axis a points. Always a
    /// right-handed frame (readers flip the slice order of a left-handed one).
    std::array<std::array<double, 3>, 3> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    /// False when the file carries no patient frame (axes then stay the identity, a guess).
    bool orientationKnown = false;
    /// DICOM Modality ("CT", "MR", ...); empty for formats that do not record it.
    std::string modality;
    /// One-line notices from reading, for the user (series chosen, slices resampled ...).
    /// Never patient data.
    std::vector<std::string> notices;

    [[nodiscard]] std::size_t voxelCount() const {
        return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
    }
    [[nodiscard]] std::size_t index(int i, int j, int k) const {
        return (static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i;
    }
    [[nodiscard]] float at(int i, int j, int k) const { return data[index(i, j, k)]; }
    /// Physical extent (mm) from the first to the last voxel centre along each axis.
    [[nodiscard]] std::array<double, 3> extent() const {
        return {(dims[0] - 1) * spacing[0], (dims[1] - 1) * spacing[1], (dims[2] - 1) * spacing[2]};
    }
    /// Radius (mm) of the sphere around that box: what the renderer's camera frames.
    [[nodiscard]] double boundingRadius() const {
        const auto e = extent();
        return 0.5 * std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    }
};

/// Minimum and maximum voxel value. Throws InputError (naming volume.source) when the volume is
/// empty or holds NaN or infinite values.
std::array<float, 2> valueRange(const Volume& volume);

/// Makes a left-handed `axes` frame right-handed by reversing the slice order (data, origin and
/// axes[2]), so that renders are never mirrored images of the patient. No-op otherwise.
void makeRightHanded(Volume& volume);

/// Checks dims > 0, data size = voxel count, spacing finite and in [1e-9, 1e9] mm, origin
/// finite, values finite; returns the value range (valueRange), which costs a pass over the
/// voxels that callers needing both need not repeat.
/// Throws InputError naming volume.source.
std::array<float, 2> validate(const Volume& volume);

}  // namespace tfs
