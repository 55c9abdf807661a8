#pragma once
// DICOM series written with GDCM for the tests: any transfer syntax GDCM encodes, a gantry tilt,
// any slice positions, several series, file names of the test's choosing, and patient tags
// holding a known name (to check that no output carries it).
#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tfs/core/volume.h"

namespace tfs::test {

enum class DicomSyntax {
    ExplicitLittle,
    ImplicitLittle,
    ExplicitBig,
    Deflated,
    JpegLossless,
    JpegLs,
    Jpeg2000Lossless,
    Rle
};

struct DicomSeriesSpec {
    int columns = 48, rows = 40;
    double pixelSpacing = 2.0;   ///< mm, square
    std::vector<double> depths;  ///< each slice's offset (mm) from `origin` along +z (LPS)
    double tiltDegrees = 0.0;    ///< gantry tilt: the column direction turned about +x
    std::array<double, 3> origin{-48.0, -40.0, -30.0};  ///< of the first slice's first pixel
    std::string seriesUid = "1.2.826.0.1.3680043.2.1125.70.1";
    std::string description = "test series", modality = "CT";
    int seriesNumber = 1;
    std::string patientName = "Testperson^Jane", patientId = "TFS-PHI-0001";
    std::string birthDate = "19700101", accession = "ACC-PHI-0001";
    DicomSyntax syntax = DicomSyntax::ExplicitLittle;
    double slope = 1.0, intercept = -1024.0;
    std::vector<std::string> names;  ///< file name per slice; default "slice-NNN.dcm"
};

/// A value at a point (LPS mm).
using Field = std::function<float(const std::array<double, 3>&)>;

/// Writes one file per entry of spec.depths into `dir` (created), stored values
/// round((field(p) - intercept) / slope) as int16 at each pixel centre p. Throws
/// std::runtime_error when GDCM cannot encode or write.
void writeDicomSeries(const std::filesystem::path& dir, const DicomSeriesSpec& spec,
                      const Field& field);

/// Trilinear interpolation of `volume` at a point of its own axis-aligned frame
/// (origin + index x spacing); `outside` beyond its voxel centres.
Field volumeField(const Volume& volume, float outside);

/// The sample CT head (samples/data/ct-head.nhdr), loaded once. Throws as loadVolume does.
const Volume& sampleCt();
/// A field of the sample CT whose centre sits at the LPS point (0, 0, 0).
Field centredCtField();

}  // namespace tfs::test
