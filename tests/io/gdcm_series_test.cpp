// DICOM series written with GDCM from the sample CT: every transfer syntax, a gantry tilt,
// variable spacing, two series in a folder, shuffled names without extension.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>

#include "dicom_series_writer.h"
#include "io_test_files.h"
#include "test_paths.h"
#include "tfs/core/error.h"
#include "tfs/io/dicom.h"
#include "tfs/io/volume_io.h"

namespace tfs {
namespace {

using test::DicomSeriesSpec;
using test::DicomSyntax;
using Vec = std::array<double, 3>;

std::vector<double> evenDepths(int n, double step) {
    std::vector<double> d;
    for (int k = 0; k < n; ++k) d.push_back(k * step);
    return d;
}

Vec voxelPosition(const Volume& v, int i, int j, int k) {
    Vec p = v.origin;
    for (int c = 0; c < 3; ++c)
        p[c] += i * v.spacing[0] * v.axes[0][c] + j * v.spacing[1] * v.axes[1][c] +
                k * v.spacing[2] * v.axes[2][c];
    return p;
}

// Mean and largest |volume - field| over the voxels at least `margin` voxels inside in x, y.
std::pair<double, double> errorAgainstField(const Volume& v, const test::Field& field, int margin) {
    double sum = 0.0, worst = 0.0;
    std::size_t n = 0;
    for (int k = 0; k < v.dims[2]; ++k)
        for (int j = margin; j < v.dims[1] - margin; ++j)
            for (int i = margin; i < v.dims[0] - margin; ++i) {
                const double e = std::abs(v.at(i, j, k) - field(voxelPosition(v, i, j, k)));
                sum += e;
                worst = std::max(worst, e);
                ++n;
            }
    return {sum / double(n), worst};
}

bool hasNotice(const Volume& v, const std::string& fragment) {
    for (const auto& n : v.notices)
        if (n.find(fragment) != std::string::npos) return true;
    return false;
}

class GdcmSyntax : public ::testing::TestWithParam<DicomSyntax> {};

TEST_P(GdcmSyntax, LoadsTheWrittenVoxelsWithGeometryAndHuType) {
    const auto dir = test::scratchDir();
    DicomSeriesSpec spec;
    spec.syntax = GetParam();
    spec.depths = evenDepths(10, 2.5);
    const auto field = test::centredCtField();
    test::writeDicomSeries(dir, spec, field);
    const Volume v = loadVolume(dir);
    EXPECT_EQ(v.dims, (std::array<int, 3>{spec.columns, spec.rows, 10}));
    EXPECT_NEAR(v.spacing[0], 2.0, 1e-6);
    EXPECT_NEAR(v.spacing[2], 2.5, 1e-6);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(v.origin[c], spec.origin[c], 1e-4);
    EXPECT_TRUE(v.orientationKnown);
    EXPECT_EQ(v.sourceType, ScalarType::Int16);  // HU after the -1024 intercept
    EXPECT_TRUE(v.notices.empty());
    const auto [mean, worst] = errorAgainstField(v, field, 0);
    EXPECT_LE(worst, 0.5 + 1e-3);  // lossless: only the rounding to stored integers
    const auto range = valueRange(v);
    EXPECT_LT(range[0], -900.0f);  // air and bone both present: the crop is not blank
    EXPECT_GT(range[1], 300.0f);
}

INSTANTIATE_TEST_SUITE_P(Syntaxes, GdcmSyntax,
                         ::testing::Values(DicomSyntax::ExplicitLittle, DicomSyntax::ImplicitLittle,
                                           DicomSyntax::ExplicitBig, DicomSyntax::Deflated,
                                           DicomSyntax::JpegLossless, DicomSyntax::JpegLs,
                                           DicomSyntax::Jpeg2000Lossless, DicomSyntax::Rle));

TEST(GdcmSeries, FractionalSlopeIsFloat) {
    const auto dir = test::scratchDir();
    DicomSeriesSpec spec;
    spec.depths = evenDepths(3, 2.0);
    spec.slope = 0.5;
    test::writeDicomSeries(dir, spec, test::centredCtField());
    const Volume v = loadVolume(dir);
    EXPECT_EQ(v.sourceType, ScalarType::Float32);
    EXPECT_LE(errorAgainstField(v, test::centredCtField(), 0).second, 0.25 + 1e-3);
}

TEST(GdcmSeries, GantryTiltIsCorrectedOntoARegularGrid) {
    const auto dir = test::scratchDir();
    DicomSeriesSpec spec;
    spec.tiltDegrees = 20.0;
    spec.depths = evenDepths(14, 2.0);
    const auto field = test::centredCtField();
    test::writeDicomSeries(dir, spec, field);
    const Volume v = loadVolume(dir);
    ASSERT_TRUE(hasNotice(v, "gantry tilt of 20 degrees corrected")) << v.notices.size();
    // Slices lie 2 cos(20) mm apart along the tilted normal; the grid is orthogonal.
    const double t = 20.0 * std::numbers::pi / 180.0;
    EXPECT_NEAR(v.spacing[2], 2.0 * std::cos(t), 1e-4);
    EXPECT_NEAR(v.axes[2][1], -std::sin(t), 1e-6);
    EXPECT_NEAR(v.axes[2][2], std::cos(t), 1e-6);
    // Corrected voxels hold the field at their claimed positions within interpolation error;
    // the slices as acquired (sheared by up to 26 mm * sin 20 = 9 mm) are far off there.
    const int margin = 6;
    const auto corrected = errorAgainstField(v, field, margin);
    Volume sheared = v;
    for (int k = 0; k < v.dims[2]; ++k)
        for (int j = 0; j < v.dims[1]; ++j)
            for (int i = 0; i < v.dims[0]; ++i) {
                Vec p = spec.origin;
                p[2] += spec.depths[k];
                p[0] += i * spec.pixelSpacing;
                p[1] += j * spec.pixelSpacing * std::cos(t);
                p[2] += j * spec.pixelSpacing * std::sin(t);
                sheared.data[sheared.index(i, j, k)] = field(p);
            }
    const auto uncorrected = errorAgainstField(sheared, field, margin);
    EXPECT_LT(corrected.first, 25.0);
    EXPECT_LT(corrected.first, 0.4 * uncorrected.first)
        << corrected.first << " vs " << uncorrected.first;
}

TEST(GdcmSeries, VariableSpacingIsResampledToTheSmallestStep) {
    const auto dir = test::scratchDir();
    DicomSeriesSpec spec;
    spec.depths = {0, 1.5, 3, 6, 7.5, 12, 13.5, 15, 19.5};
    const auto field = test::centredCtField();
    test::writeDicomSeries(dir, spec, field);
    const Volume v = loadVolume(dir);
    ASSERT_TRUE(hasNotice(v, "slice spacing varies (1.5 mm to 4.5 mm): resampled to 14 slices"))
        << (v.notices.empty() ? "" : v.notices[0]);
    EXPECT_EQ(v.dims[2], 14);
    EXPECT_NEAR(v.spacing[2], 1.5, 1e-6);
    // Where a slice was acquired the voxels are exact; between, linear along z.
    for (double d : {0.0, 6.0, 12.0, 19.5}) {
        const int k = static_cast<int>(std::lround(d / 1.5));
        double worst = 0.0;
        for (int j = 0; j < v.dims[1]; ++j)
            for (int i = 0; i < v.dims[0]; ++i)
                worst = std::max(
                    worst, double(std::abs(v.at(i, j, k) - field(voxelPosition(v, i, j, k)))));
        EXPECT_LE(worst, 0.5 + 1e-3) << "slice at " << d;
    }
    EXPECT_LT(errorAgainstField(v, field, 0).first, 40.0);
}

TEST(GdcmSeries, MissingSlicesBeyondTheToleranceAreRefusedNamingTheGap) {
    const auto dir = test::scratchDir();
    DicomSeriesSpec spec;
    spec.depths = {0, 1, 2, 3, 13, 14};
    test::writeDicomSeries(dir, spec, test::centredCtField());
    test::expectInputError(dir,
                           "slice-003.dcm and slice-004.dcm lie 10 mm apart, more than 8 "
                           "times the smallest slice step (1 mm)");
}

TEST(GdcmSeries, TwoSeriesInAFolderLargestByDefaultOthersBySelector) {
    const auto dir = test::scratchDir();
    DicomSeriesSpec a;
    a.depths = evenDepths(8, 2.0);
    a.description = "head 2 mm";
    a.names = {};
    for (int k = 0; k < 8; ++k) a.names.push_back("a" + std::to_string(k));
    DicomSeriesSpec b = a;
    b.seriesUid = "1.2.826.0.1.3680043.2.1125.70.2";
    b.seriesNumber = 2;
    b.description = "scout";
    b.depths = evenDepths(3, 5.0);
    b.names = {"b0", "b1", "b2"};
    test::writeDicomSeries(dir, b, test::centredCtField());
    test::writeDicomSeries(dir, a, test::centredCtField());

    const auto list = listDicomSeries(dir);
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[0].uid, a.seriesUid);
    EXPECT_EQ(list[0].slices, 8);
    EXPECT_EQ(list[0].description, "head 2 mm");
    EXPECT_EQ(list[1].modality, "CT");
    EXPECT_EQ(list[1].slices, 3);

    const Volume largest = loadVolume(dir);
    EXPECT_EQ(largest.dims[2], 8);
    ASSERT_EQ(largest.notices.size(), 1u);
    EXPECT_NE(largest.notices[0].find("folder holds 2 DICOM series; reading the largest, number 1"),
              std::string::npos)
        << largest.notices[0];
    LoadOptions second;
    second.series = "2";
    EXPECT_EQ(loadVolume(dir, second).dims[2], 3);
    second.series = b.seriesUid;
    EXPECT_EQ(loadVolume(dir, second).dims[2], 3);
    EXPECT_TRUE(loadVolume(dir, second).notices.empty());
    second.series = "3";
    EXPECT_THROW((void)loadVolume(dir, second), InputError);
    // One file of a series given alone reads its whole series.
    EXPECT_EQ(loadVolume(dir / "b1").dims[2], 3);
}

TEST(GdcmSeries, ShuffledNamesWithoutExtensionStackByPosition) {
    const auto dir = test::scratchDir();
    DicomSeriesSpec spec;
    spec.depths = evenDepths(9, 3.0);
    for (int k = 0; k < 9; ++k) spec.names.push_back("IM" + std::to_string(1000 + 37 * k));
    std::mt19937 rng(13);
    std::shuffle(spec.names.begin(), spec.names.end(), rng);
    const auto field = test::centredCtField();
    test::writeDicomSeries(dir, spec, field);
    const Volume v = loadVolume(dir);
    EXPECT_EQ(v.dims[2], 9);
    EXPECT_LE(errorAgainstField(v, field, 0).second, 0.5 + 1e-3);
}

TEST(GdcmSeries, PatientFieldsOnlyOnRequest) {
    const auto dir = test::scratchDir();
    DicomSeriesSpec spec;
    spec.depths = evenDepths(2, 2.0);
    test::writeDicomSeries(dir, spec, test::centredCtField());
    const PatientFields p = readPatientFields(dir);
    EXPECT_EQ(p.name, spec.patientName);
    EXPECT_EQ(p.id, spec.patientId);
    EXPECT_EQ(p.birthDate, spec.birthDate);
    EXPECT_EQ(p.accessionNumber, spec.accession);
}

TEST(GdcmSeriesErrors, BadSeriesAreOneLine) {
    const auto root = test::scratchDir();
    DicomSeriesSpec spec;
    spec.depths = evenDepths(4, 2.0);
    // Mixed sizes.
    test::writeDicomSeries(root / "mixed", spec, test::centredCtField());
    DicomSeriesSpec other = spec;
    other.columns = 32;
    other.depths = {10.0};
    other.names = {"odd.dcm"};
    test::writeDicomSeries(root / "mixed", other, test::centredCtField());
    test::expectInputError(root / "mixed", "pixels in a series of");
    // A truncated uncompressed slice and a truncated JPEG 2000 one.
    test::writeDicomSeries(root / "cut", spec, test::centredCtField());
    const auto cut = root / "cut" / "slice-002.dcm";
    std::filesystem::resize_file(cut, std::filesystem::file_size(cut) - 1000);
    test::expectInputError(root / "cut", "slice-002.dcm: DICOM file is truncated");
    spec.syntax = DicomSyntax::Jpeg2000Lossless;
    test::writeDicomSeries(root / "cutj2k", spec, test::centredCtField());
    const auto cutj = root / "cutj2k" / "slice-001.dcm";
    std::filesystem::resize_file(cutj, std::filesystem::file_size(cutj) / 2);
    test::expectInputError(root / "cutj2k", "slice-001.dcm: DICOM file is truncated");
}

}  // namespace
}  // namespace tfs

namespace tfs {
namespace {

// The size of a file's part before its pixel data: where a cut lands in the header.
std::uintmax_t headerBytes(const std::filesystem::path& file) {
    const std::string bytes = [&] {
        std::ifstream in(file, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    // (7FE0,0010) in little or big endian.
    const std::string le("\xe0\x7f\x10\x00", 4), be("\x7f\xe0\x00\x10", 4);
    std::size_t at = bytes.rfind(le);
    if (at == std::string::npos) at = bytes.rfind(be);
    return at == std::string::npos ? bytes.size() : at;
}

TEST(GdcmSeriesErrors, ASliceCutAnywhereInItsHeaderIsNamedNotSkippedOrFatal) {
    // GDCM aborts on some such files and skips others; either way a slice went missing without a
    // word (the gap was resampled over). Every cut must be an InputError naming the file.
    const auto root = test::scratchDir();
    for (DicomSyntax syntax : {DicomSyntax::ExplicitLittle, DicomSyntax::ImplicitLittle,
                               DicomSyntax::ExplicitBig, DicomSyntax::JpegLossless}) {
        DicomSeriesSpec spec;
        spec.depths = evenDepths(6, 2.0);
        spec.syntax = syntax;
        const auto good = root / ("good" + std::to_string(int(syntax)));
        test::writeDicomSeries(good, spec, test::centredCtField());
        ASSERT_NO_THROW((void)loadVolume(good));
        const auto header = headerBytes(good / "slice-003.dcm");
        ASSERT_GT(header, 300u);
        for (std::uintmax_t cut = 0; cut < header; cut += 23) {
            const auto dir = root / ("cut" + std::to_string(int(syntax)));
            std::filesystem::remove_all(dir);
            std::filesystem::copy(good, dir);
            std::filesystem::resize_file(dir / "slice-003.dcm", cut);
            SCOPED_TRACE("syntax " + std::to_string(int(syntax)) + ", cut at " +
                         std::to_string(cut) + " of " + std::to_string(header));
            test::expectInputError(dir, "slice-003.dcm: ");
        }
    }
    // Overwritten with garbage of the same size, or its preamble and marker zeroed.
    DicomSeriesSpec spec;
    spec.depths = evenDepths(6, 2.0);
    const auto junk = root / "junk";
    test::writeDicomSeries(junk, spec, test::centredCtField());
    std::string bytes(std::filesystem::file_size(junk / "slice-002.dcm"), '\0');
    std::ofstream(junk / "slice-002.dcm", std::ios::binary | std::ios::trunc) << bytes;
    test::expectInputError(junk, "slice-002.dcm: named as DICOM but not a DICOM file");
}

}  // namespace
}  // namespace tfs
