#include <gtest/gtest.h>
#include <vtkXMLImageDataWriter.h>

#include <fstream>
#include <iterator>
#include <random>

#include "io_test_files.h"
#include "test_paths.h"
#include "tfs/io/volume_io.h"
#include "vtk_test_images.h"

namespace tfs {
namespace {

using test::rampValue;

const std::array<int, 3> kDims{5, 4, 3};

enum class Mode { Appended, Compressed, Ascii };

void writeVti(vtkImageData* image, const std::filesystem::path& path, Mode mode) {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(path.string().c_str());
    if (mode == Mode::Ascii) writer->SetDataModeToAscii();
    if (mode != Mode::Compressed) writer->SetCompressorTypeToNone();
    ASSERT_EQ(writer->Write(), 1);
}

TEST(Vti, RoundTripsValuesSpacingAndOriginInEveryDataMode) {
    const auto dir = test::scratchDir();
    int n = 0;
    for (Mode mode : {Mode::Appended, Mode::Compressed, Mode::Ascii}) {
        const auto path = dir / ("ramp" + std::to_string(n++) + ".vti");
        writeVti(test::rampImage(kDims, VTK_UNSIGNED_SHORT, 100.0f, {0.5, 0.75, 2.5}, {4, -6, 8}),
                 path, mode);
        const Volume v = loadVolume(path);
        EXPECT_EQ(v.dims, kDims);
        EXPECT_DOUBLE_EQ(v.spacing[1], 0.75);
        EXPECT_DOUBLE_EQ(v.spacing[2], 2.5);
        EXPECT_DOUBLE_EQ(v.origin[0], 4.0);
        EXPECT_DOUBLE_EQ(v.origin[1], -6.0);
        EXPECT_EQ(v.sourceType, ScalarType::UInt16);
        EXPECT_EQ(
            test::countMismatches(v, [](int i, int j, int k) { return rampValue(i, j, k, 100); }),
            0)
            << path;
    }
}

TEST(Vti, Float32AndInt16) {
    const auto dir = test::scratchDir();
    writeVti(test::rampImage(kDims, VTK_FLOAT, -0.5f), dir / "f.vti", Mode::Compressed);
    EXPECT_EQ(test::countMismatches(loadVolume(dir / "f.vti"),
                                    [](int i, int j, int k) { return rampValue(i, j, k, -0.5f); }),
              0);
    writeVti(test::rampImage(kDims, VTK_SHORT, -1000.0f), dir / "s.vti", Mode::Appended);
    const Volume s = loadVolume(dir / "s.vti");
    EXPECT_EQ(s.sourceType, ScalarType::Int16);
    EXPECT_EQ(
        test::countMismatches(s, [](int i, int j, int k) { return rampValue(i, j, k, -1000); }), 0);
}

TEST(VtiErrors, VectorDataMislabelledGarbageTruncatedAndEmpty) {
    const auto dir = test::scratchDir();
    writeVti(test::rampImage(kDims, VTK_FLOAT, 0, {1, 1, 1}, {0, 0, 0}, 3), dir / "vec.vti",
             Mode::Appended);
    test::expectInputError(dir / "vec.vti", "3-component");

    test::writeFile(dir / "picture.vti", "", test::pngSignature());
    test::expectInputError(dir / "picture.vti", "is not a VTK XML image file");
    std::mt19937 rng(3);
    std::vector<unsigned char> noise(1500);
    for (auto& b : noise) b = static_cast<unsigned char>(rng());
    test::writeFile(dir / "noise.vti", "", noise);
    test::expectInputError(dir / "noise.vti", "is not a VTK XML image file");

    writeVti(test::rampImage({30, 30, 30}, VTK_SHORT), dir / "full.vti", Mode::Appended);
    std::filesystem::copy_file(dir / "full.vti", dir / "cut.vti");
    std::filesystem::resize_file(dir / "cut.vti", std::filesystem::file_size(dir / "full.vti") / 2);
    test::expectInputError(dir / "cut.vti", "is truncated");

    // Well-formed XML whose inline array holds 3 of the 64 values the extent needs.
    test::writeFile(dir / "short.vti",
                    "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" "
                    "byte_order=\"LittleEndian\">\n<ImageData WholeExtent=\"0 3 0 3 0 3\" "
                    "Origin=\"0 0 0\" Spacing=\"1 1 1\">\n<Piece Extent=\"0 3 0 3 0 3\">"
                    "<PointData Scalars=\"s\"><DataArray type=\"Float32\" Name=\"s\" "
                    "format=\"ascii\">1 2 3</DataArray></PointData></Piece></ImageData>\n"
                    "</VTKFile>\n");
    test::expectInputError(dir / "short.vti", "cannot read VTK XML image data");

    vtkNew<vtkImageData> empty;
    empty->SetDimensions(4, 4, 4);
    writeVti(empty, dir / "empty.vti", Mode::Appended);
    test::expectInputError(dir / "empty.vti", "holds no scalar voxel data");
}

TEST(VtiErrors, ARawAppendedBlockClaimingMoreThanTheExtentIsRefused) {
    // Issue 17: a block header of 0xFFFFFFF0 bytes for a 60-voxel array loaded without a word.
    const auto path = test::scratchDir() / "raw.vti";
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(test::rampImage(kDims, VTK_SHORT, 0.0f));
    writer->SetFileName(path.string().c_str());
    writer->SetCompressorTypeToNone();
    writer->SetEncodeAppendedData(0);
    ASSERT_EQ(writer->Write(), 1);
    EXPECT_EQ(loadVolume(path).dims, kDims);
    std::ifstream in(path, std::ios::binary);
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    in.close();
    const auto underscore = text.find('_', text.find("<AppendedData"));
    ASSERT_NE(underscore, std::string::npos);
    for (int i = 1; i <= 4; ++i) text[underscore + i] = i == 1 ? '\xF0' : '\xFF';
    test::writeFile(path, text);
    test::expectInputError(path, "claims 4294967280 bytes");
}

}  // namespace
}  // namespace tfs
