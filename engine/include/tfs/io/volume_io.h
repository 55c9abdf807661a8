#pragma once
// Reading volumes from the standard medical formats through VTK's readers (VTK stays private to
// the io module: no VTK type appears in this header).
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "tfs/core/volume.h"

namespace tfs {

/// How to read a headerless raw file.
struct RawLayout {
    std::array<int, 3> dims{0, 0, 0};
    ScalarType type = ScalarType::UInt8;
    bool bigEndian = false;
    std::array<double, 3> spacing{1.0, 1.0, 1.0};
    std::size_t headerBytes = 0;  ///< bytes to skip at the start
};

/// How to read a volume beyond what its path says.
struct LoadOptions {
    std::optional<RawLayout> raw;  ///< read as headerless raw data with this layout
    /// DICOM: the series to read, a SeriesInstanceUID or its 1-based number in
    /// listDicomSeries (tfs/io/dicom.h); empty reads the largest (with a notice when there are
    /// several).
    std::string series;
};

/// Reads a volume, choosing the reader from the path: a folder, a DICOMDIR, a *.dcm file or a
/// file of any name that starts like DICOM (its whole series is read) are DICOM; .nrrd/.nhdr
/// (attached or detached header, raw, gzip or ascii, any endianness), .mhd/.mha, .nii/.nii.gz,
/// .vti (extensions in any case). With `raw`, the file is read as headerless raw data with that
/// layout whatever its name; its size must match the layout exactly.
/// Keeps data units (rescale slope/intercept applied for DICOM, scl_slope/scl_inter for NIfTI),
/// spacing, origin and the patient frame (Volume::axes, orientationKnown: DICOM orientation,
/// NIfTI sform/qform, NRRD space directions, MetaImage TransformMatrix), always right-handed
/// (a left-handed file has its slice order reversed). Voxel (i, j, k) is the file's own order,
/// x fastest; for DICOM it is column i, row j of the k-th slice by ascending position along
/// the slice normal, the origin being that first slice's ImagePositionPatient; a gantry tilt
/// and variable slice spacing are resampled onto a regular grid, each with a notice in
/// Volume::notices. Origins with a known frame are in LPS mm (NIfTI's RAS is converted).
/// Sets sourceType (for DICOM the type of the rescaled values: int16 for HU, float32 for a
/// fractional slope) and source; the result has passed validate().
/// Throws InputError naming the path: missing file, unknown extension, a file that is not what
/// its extension says, truncated or corrupt data, dims that do not match the file size,
/// unsupported scalar type, vector or 4-D data, NaN or infinite values, a DICOM folder with no
/// image, an unknown series, duplicated slices or a gap of missing slices, DICOM images of
/// different sizes, or a transfer syntax GDCM cannot decode.
Volume loadVolume(const std::filesystem::path& path, const LoadOptions& options);
/// loadVolume(path, {raw}).
Volume loadVolume(const std::filesystem::path& path, const std::optional<RawLayout>& raw = {});

/// A summary for `tfstudio-cli info`.
struct VolumeInfo {
    std::array<int, 3> dims;
    std::array<double, 3> spacing;
    std::array<double, 3> origin;
    ScalarType sourceType;
    float minValue, maxValue;
    double mean, stddev;                 ///< stddev of the population (divides by n)
    std::array<float, 5> percentiles;    ///< 1, 25, 50, 75, 99 %, linear between order statistics
    std::vector<std::size_t> histogram;  ///< counts in equal bins over [minValue, maxValue]
};
/// Statistics of the voxel values. A constant volume puts every voxel in the first bin.
/// Throws InputError (naming volume.source) on an empty volume, non-finite values or
/// histogramBins < 1.
VolumeInfo describe(const Volume& volume, int histogramBins = 64);

}  // namespace tfs
