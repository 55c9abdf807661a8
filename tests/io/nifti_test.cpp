#include <gtest/gtest.h>
#include <vtkNIFTIImageWriter.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "io_test_files.h"
#include "test_paths.h"
#include "tfs/io/volume_io.h"
#include "vtk_test_images.h"

namespace tfs {
namespace {

using test::rampValue;

const std::array<int, 3> kDims{5, 4, 3};

void writeNifti(vtkImageData* image, const std::filesystem::path& path, double slope = 1.0,
                double intercept = 0.0, int timeDimension = 0) {
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(path.string().c_str());
    writer->SetRescaleSlope(slope);
    writer->SetRescaleIntercept(intercept);
    if (timeDimension > 0) writer->SetTimeDimension(timeDimension);
    writer->Write();
    ASSERT_EQ(writer->GetErrorCode(), 0u);
}

TEST(Nifti, Int16RoundTripKeepsValuesSpacingAndOrigin) {
    const auto dir = test::scratchDir();
    for (const char* name : {"ramp.nii", "ramp.nii.gz"}) {
        writeNifti(test::rampImage(kDims, VTK_SHORT, -300.0f, {0.5, 0.75, 2.5}, {4, -6, 8}),
                   dir / name);
        const Volume v = loadVolume(dir / name);
        EXPECT_EQ(v.dims, kDims) << name;
        EXPECT_NEAR(v.spacing[0], 0.5, 1e-6);
        EXPECT_NEAR(v.spacing[1], 0.75, 1e-6);
        EXPECT_NEAR(v.spacing[2], 2.5, 1e-6);
        // The file's RAS (4, -6, 8) in the patient frame LPS; its axes point right, anterior.
        EXPECT_NEAR(v.origin[0], -4.0, 1e-5);
        EXPECT_NEAR(v.origin[1], 6.0, 1e-5);
        EXPECT_NEAR(v.origin[2], 8.0, 1e-5);
        EXPECT_TRUE(v.orientationKnown);
        EXPECT_NEAR(v.axes[0][0], -1.0, 1e-9);
        EXPECT_NEAR(v.axes[1][1], -1.0, 1e-9);
        EXPECT_NEAR(v.axes[2][2], 1.0, 1e-9);
        EXPECT_EQ(v.sourceType, ScalarType::Int16);
        EXPECT_EQ(
            test::countMismatches(v, [](int i, int j, int k) { return rampValue(i, j, k, -300); }),
            0)
            << name;
    }
}

TEST(Nifti, AppliesSclSlopeAndIntercept) {
    const auto path = test::scratchDir() / "scaled.nii";
    writeNifti(test::rampImage(kDims, VTK_UNSIGNED_SHORT), path, 2.0, -1024.0);
    const Volume v = loadVolume(path);
    EXPECT_EQ(test::countMismatches(
                  v, [](int i, int j, int k) { return 2.0f * rampValue(i, j, k) - 1024.0f; }),
              0);
}

TEST(Nifti, UInt8AndFloat32) {
    const auto dir = test::scratchDir();
    writeNifti(test::rampImage(kDims, VTK_UNSIGNED_CHAR), dir / "u8.nii.gz");
    EXPECT_EQ(test::countMismatches(loadVolume(dir / "u8.nii.gz"),
                                    [](int i, int j, int k) { return rampValue(i, j, k); }),
              0);
    writeNifti(test::rampImage(kDims, VTK_FLOAT, 0.125f), dir / "f.nii");
    const Volume f = loadVolume(dir / "f.nii");
    EXPECT_EQ(f.sourceType, ScalarType::Float32);
    EXPECT_EQ(
        test::countMismatches(f, [](int i, int j, int k) { return rampValue(i, j, k, 0.125f); }),
        0);
}

TEST(NiftiErrors, MislabelledTruncatedVectorAndTimeSeries) {
    const auto dir = test::scratchDir();
    test::writeFile(dir / "picture.nii", "", test::pngSignature());
    test::expectInputError(dir / "picture.nii", "is not a NIfTI file");

    writeNifti(test::rampImage({40, 30, 20}, VTK_SHORT), dir / "full.nii");
    const auto size = std::filesystem::file_size(dir / "full.nii");
    std::filesystem::copy_file(dir / "full.nii", dir / "cut.nii");
    std::filesystem::resize_file(dir / "cut.nii", size - 1000);
    test::expectInputError(dir / "cut.nii", "declares 48000 bytes of voxels");

    writeNifti(test::rampImage({40, 30, 20}, VTK_SHORT), dir / "full.nii.gz");
    std::filesystem::copy_file(dir / "full.nii.gz", dir / "cut.nii.gz");
    std::filesystem::resize_file(dir / "cut.nii.gz",
                                 std::filesystem::file_size(dir / "full.nii.gz") / 2);
    test::expectInputError(dir / "cut.nii.gz", "cannot read NIfTI data");

    writeNifti(test::rampImage(kDims, VTK_FLOAT, 0, {1, 1, 1}, {0, 0, 0}, 3), dir / "vec.nii");
    test::expectInputError(dir / "vec.nii", "3-component");

    writeNifti(test::rampImage(kDims, VTK_FLOAT, 0, {1, 1, 1}, {0, 0, 0}, 2), dir / "time.nii", 1.0,
               0.0, 2);
    test::expectInputError(dir / "time.nii", "2 time points");
}

TEST(NiftiErrors, NonFiniteFloatData) {
    auto image = test::rampImage(kDims, VTK_FLOAT);
    image->SetScalarComponentFromFloat(1, 2, 0, 0, std::numeric_limits<float>::quiet_NaN());
    const auto path = test::scratchDir() / "nan.nii";
    writeNifti(image, path);
    test::expectInputError(path, "NaN");
}

TEST(RealData, MricronCh2Template) {
    const std::filesystem::path path = "/usr/share/mricron/templates/ch2.nii.gz";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
    const auto start = std::chrono::steady_clock::now();
    const Volume v = loadVolume(path);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("[ info     ] ch2.nii.gz loaded in %.1f ms\n", ms);
    EXPECT_EQ(v.dims, (std::array<int, 3>{181, 217, 181}));
    EXPECT_EQ(v.sourceType, ScalarType::UInt8);
    EXPECT_NEAR(v.spacing[0], 1.0, 1e-6);
    const auto [lo, hi] = valueRange(v);
    EXPECT_GE(lo, 0.0f);
    EXPECT_LE(hi, 255.0f);
    EXPECT_GT(hi, lo);
}

}  // namespace
}  // namespace tfs
