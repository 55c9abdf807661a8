#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dicom_writer.h"
#include "io_test_files.h"
#include "test_paths.h"
#include "tfs/io/volume_io.h"

namespace tfs {
namespace {

constexpr int kColumns = 5, kRows = 4, kSlices = 3;

// HU of column i, row j of the k-th slice (counted from the lowest position).
float hu(int i, int j, int k) { return 10.0f * test::rampValue(i, j, k) - 1000.0f; }

test::DicomSlice ctSlice(int k, double z) {
    test::DicomSlice s;
    s.rows = kRows;
    s.columns = kColumns;
    s.pixelSpacing = 0.7;
    s.sliceThickness = 3.0;  // deliberately not the 2.5 mm slice spacing
    s.intercept = -1024.0;
    s.position = {-50.0, -60.0, z};
    s.instance = k + 1;
    for (int r = 0; r < kRows; ++r)
        for (int c = 0; c < kColumns; ++c)
            s.stored.push_back(static_cast<std::int32_t>(hu(c, r, k) + 1024.0f));
    return s;
}

// Slices written under names that sort in neither position order.
void writeSeries(const std::filesystem::path& dir, const std::vector<test::DicomSlice>& slices) {
    const char* names[] = {"c.dcm", "a.dcm", "b.dcm", "e.dcm", "d.dcm"};
    for (std::size_t k = 0; k < slices.size(); ++k)
        test::writeFile(dir / names[k % 5], "", test::dicomFile(slices[k]));
}

TEST(Dicom, CtSeriesKeepsHuSpacingOriginAndSliceOrder) {
    const auto dir = test::scratchDir();
    std::vector<test::DicomSlice> slices;
    for (int k = 0; k < kSlices; ++k) slices.push_back(ctSlice(k, 10.0 + 2.5 * k));
    writeSeries(dir, slices);
    const Volume v = loadVolume(dir);
    EXPECT_EQ(v.dims, (std::array<int, 3>{kColumns, kRows, kSlices}));
    EXPECT_NEAR(v.spacing[0], 0.7, 1e-5);
    EXPECT_NEAR(v.spacing[1], 0.7, 1e-5);
    EXPECT_NEAR(v.spacing[2], 2.5, 1e-4);  // from ImagePositionPatient, not SliceThickness
    EXPECT_NEAR(v.origin[0], -50.0, 1e-4);
    EXPECT_NEAR(v.origin[1], -60.0, 1e-4);
    EXPECT_NEAR(v.origin[2], 10.0, 1e-4);
    EXPECT_EQ(v.sourceType, ScalarType::Int16);  // HU: stored uint16 minus 1024
    EXPECT_EQ(v.source, dir.string());
    EXPECT_EQ(test::countMismatches(v, hu), 0);
}

TEST(Dicom, PositionsDescendingWithInstanceNumberStillStackUpwards) {
    const auto dir = test::scratchDir();
    std::vector<test::DicomSlice> slices;
    for (int k = 0; k < kSlices; ++k) {
        slices.push_back(ctSlice(k, -5.0 + 2.5 * k));
        slices.back().instance = kSlices - k;
    }
    writeSeries(dir, slices);
    const Volume v = loadVolume(dir);
    EXPECT_NEAR(v.origin[2], -5.0, 1e-4);
    EXPECT_EQ(test::countMismatches(v, hu), 0);
}

TEST(Dicom, SignedPixelsWithFractionalSlope) {
    const auto dir = test::scratchDir();
    std::vector<test::DicomSlice> slices;
    for (int k = 0; k < kSlices; ++k) {
        test::DicomSlice s = ctSlice(k, 2.0 * k);
        s.signedPixels = true;
        s.slope = 0.5;
        s.intercept = -100.0;
        s.stored.clear();
        for (int r = 0; r < kRows; ++r)
            for (int c = 0; c < kColumns; ++c)
                s.stored.push_back(static_cast<std::int32_t>(test::rampValue(c, r, k, -60.0f)));
        slices.push_back(s);
    }
    writeSeries(dir, slices);
    const Volume v = loadVolume(dir);
    EXPECT_EQ(v.sourceType, ScalarType::Float32);  // a fractional slope makes fractional values
    EXPECT_NEAR(v.spacing[2], 2.0, 1e-4);
    EXPECT_EQ(test::countMismatches(v,
                                    [](int i, int j, int k) {
                                        return 0.5f * test::rampValue(i, j, k, -60.0f) - 100.0f;
                                    }),
              0);
}

TEST(DicomErrors, EmptyOrNonDicomFolder) {
    const auto dir = test::scratchDir();
    test::expectInputError(dir, "no readable DICOM");
    test::writeFile(dir / "picture.dcm", "", test::pngSignature());
    test::writeFile(dir / "notes.txt", "not an image");
    test::expectInputError(dir, "no readable DICOM");
}

TEST(Dicom, TwoSeriesInOneFolderReadTheLargestWithANotice) {
    const auto dir = test::scratchDir();
    std::vector<test::DicomSlice> slices;
    for (int k = 0; k < 5; ++k) {
        slices.push_back(ctSlice(k % 3, 2.5 * (k % 3)));
        if (k >= 3) slices.back().seriesUid = "1.2.826.0.1.3680043.2.1125.7.2";
    }
    writeSeries(dir, slices);
    const Volume v = loadVolume(dir);
    EXPECT_EQ(v.dims[2], 3);
    ASSERT_EQ(v.notices.size(), 1u);
    EXPECT_NE(v.notices[0].find("2 DICOM series"), std::string::npos) << v.notices[0];
}

TEST(Dicom, AMissingSliceIsInterpolatedWithANotice) {
    const auto dir = test::scratchDir();
    writeSeries(dir, {ctSlice(0, 0.0), ctSlice(1, 2.5), ctSlice(2, 7.5)});
    const Volume v = loadVolume(dir);
    EXPECT_EQ(v.dims[2], 4);
    EXPECT_NEAR(v.spacing[2], 2.5, 1e-6);
    ASSERT_EQ(v.notices.size(), 1u);
    EXPECT_NE(v.notices[0].find("resampled to 4 slices 2.5 mm apart"), std::string::npos)
        << v.notices[0];
    // The missing slice at 5 mm is the mean of its neighbours at 2.5 and 7.5 mm.
    EXPECT_FLOAT_EQ(v.at(2, 1, 2), 0.5f * (hu(2, 1, 1) + hu(2, 1, 2)));
}

TEST(DicomErrors, DuplicatedSlice) {
    const auto dir = test::scratchDir();
    const auto dup = dir / "dup";
    std::filesystem::create_directory(dup);
    writeSeries(dup, {ctSlice(0, 0.0), ctSlice(1, 2.5), ctSlice(2, 2.5)});
    test::expectInputError(dup, "same position");
}

TEST(DicomErrors, TruncatedPixelData) {
    const auto dir = test::scratchDir();
    writeSeries(dir, {ctSlice(0, 0.0), ctSlice(1, 2.5), ctSlice(2, 5.0)});
    std::filesystem::resize_file(dir / "a.dcm", std::filesystem::file_size(dir / "a.dcm") - 12);
    test::expectInputError(dir, "a.dcm: DICOM file is truncated (pixel data holds 28 of 40 bytes)");
}

TEST(DicomErrors, EncapsulatedLengthInAnUncompressedSyntax) {
    const auto dir = test::scratchDir();
    writeSeries(dir, {ctSlice(0, 0.0), ctSlice(1, 2.5)});
    // Mark the pixel data as encapsulated (undefined length) in an explicit little endian file.
    auto bytes = test::dicomFile(ctSlice(1, 2.5));
    const std::size_t at = bytes.size() - 2 * kRows * kColumns - 4;
    for (int b = 0; b < 4; ++b) bytes[at + b] = 0xFF;
    test::writeFile(dir / "a.dcm", "", bytes);
    test::expectInputError(dir, "a.dcm: DICOM file GDCM cannot parse (truncated or corrupt?)");
}

TEST(DicomErrors, UnknownTransferSyntax) {
    const auto dir = test::scratchDir();
    writeSeries(dir, {ctSlice(0, 0.0), ctSlice(1, 2.5)});
    auto bytes = test::dicomFile(ctSlice(1, 2.5));
    const std::string known = "1.2.840.10008.1.2.1", unknown = "1.2.840.10008.9.9.9";
    const auto at = std::search(bytes.begin(), bytes.end(), known.begin(), known.end());
    ASSERT_NE(at, bytes.end());
    std::copy(unknown.begin(), unknown.end(), at);
    test::writeFile(dir / "a.dcm", "", bytes);
    test::expectInputError(dir, "a.dcm: unknown DICOM transfer syntax 1.2.840.10008.9.9.9");
}

}  // namespace
}  // namespace tfs
