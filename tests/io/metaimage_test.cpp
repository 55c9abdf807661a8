#include <gtest/gtest.h>

#include <random>

#include "io_test_files.h"
#include "test_paths.h"
#include "tfs/io/volume_io.h"

namespace tfs {
namespace {

using test::encode;
using test::ramp;
using test::rampValue;
using test::writeFile;

const std::array<int, 3> kDims{5, 4, 3};

std::string mhdHeader(const std::string& elementType, bool msb, const std::string& dataFile,
                      const std::string& extra = "", bool compressed = false) {
    return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = " +
           std::string(msb ? "True" : "False") +
           "\nCompressedData = " + (compressed ? "True" : "False") +
           "\nOffset = 1.5 -2 30\nElementSpacing = 0.5 0.75 2.5\nDimSize = 5 4 3\n" + extra +
           "ElementType = " + elementType + "\nElementDataFile = " + dataFile + "\n";
}

TEST(MetaImage, DetachedInt16KeepsValuesSpacingAndOrigin) {
    const auto dir = test::scratchDir();
    writeFile(dir / "ramp.raw", "", encode(ramp(kDims, -300.0f), ScalarType::Int16, false));
    writeFile(dir / "ramp.mhd", mhdHeader("MET_SHORT", false, "ramp.raw"));
    const Volume v = loadVolume(dir / "ramp.mhd");
    EXPECT_EQ(v.dims, kDims);
    EXPECT_DOUBLE_EQ(v.spacing[0], 0.5);
    EXPECT_DOUBLE_EQ(v.spacing[1], 0.75);
    EXPECT_DOUBLE_EQ(v.spacing[2], 2.5);
    EXPECT_DOUBLE_EQ(v.origin[0], 1.5);
    EXPECT_DOUBLE_EQ(v.origin[1], -2.0);
    EXPECT_DOUBLE_EQ(v.origin[2], 30.0);
    EXPECT_EQ(v.sourceType, ScalarType::Int16);
    EXPECT_EQ(
        test::countMismatches(v, [](int i, int j, int k) { return rampValue(i, j, k, -300); }), 0);
}

TEST(MetaImage, BigEndianUInt16AndAttachedFloat) {
    const auto dir = test::scratchDir();
    writeFile(dir / "be.raw", "", encode(ramp(kDims, 2000.0f), ScalarType::UInt16, true));
    writeFile(dir / "be.mhd", mhdHeader("MET_USHORT", true, "be.raw"));
    const Volume a = loadVolume(dir / "be.mhd");
    EXPECT_EQ(a.sourceType, ScalarType::UInt16);
    EXPECT_EQ(
        test::countMismatches(a, [](int i, int j, int k) { return rampValue(i, j, k, 2000); }), 0);

    writeFile(dir / "f.mha", mhdHeader("MET_FLOAT", false, "LOCAL"),
              encode(ramp(kDims, 0.25f), ScalarType::Float32, false));
    const Volume b = loadVolume(dir / "f.mha");
    EXPECT_EQ(b.sourceType, ScalarType::Float32);
    EXPECT_EQ(
        test::countMismatches(b, [](int i, int j, int k) { return rampValue(i, j, k, 0.25f); }), 0);

    writeFile(dir / "u8.mha", mhdHeader("MET_UCHAR", false, "LOCAL"),
              encode(ramp(kDims), ScalarType::UInt8));
    EXPECT_EQ(test::countMismatches(loadVolume(dir / "u8.mha"),
                                    [](int i, int j, int k) { return rampValue(i, j, k); }),
              0);
}

TEST(MetaImage, CompressedLocalDataAndHeaderSize) {
    const auto dir = test::scratchDir();
    writeFile(dir / "z.mha", mhdHeader("MET_SHORT", false, "LOCAL", "", true),
              test::gzip(encode(ramp(kDims, -50.0f), ScalarType::Int16)));
    EXPECT_EQ(test::countMismatches(loadVolume(dir / "z.mha"),
                                    [](int i, int j, int k) { return rampValue(i, j, k, -50); }),
              0);

    writeFile(dir / "skip.raw", std::string(16, '#'), encode(ramp(kDims), ScalarType::UInt16));
    writeFile(dir / "skip.mhd", mhdHeader("MET_USHORT", false, "skip.raw", "HeaderSize = 16\n"));
    EXPECT_EQ(test::countMismatches(loadVolume(dir / "skip.mhd"),
                                    [](int i, int j, int k) { return rampValue(i, j, k); }),
              0);
}

TEST(MetaImageErrors, TruncatedData) {
    const auto dir = test::scratchDir();
    auto bytes = encode(ramp(kDims), ScalarType::Int16);
    bytes.resize(bytes.size() - 10);
    writeFile(dir / "short.raw", "", bytes);
    writeFile(dir / "short.mhd", mhdHeader("MET_SHORT", false, "short.raw"));
    test::expectInputError(dir / "short.mhd",
                           "short.raw: holds 110 bytes, dimensions and type need 120 bytes");
}

TEST(MetaImageErrors, MissingDataFile) {
    const auto dir = test::scratchDir();
    writeFile(dir / "lost.mhd", mhdHeader("MET_SHORT", false, "nowhere.raw"));
    test::expectInputError(dir / "lost.mhd", "nowhere.raw: file not found");
}

TEST(MetaImageErrors, MislabelledAndGarbage) {
    const auto dir = test::scratchDir();
    writeFile(dir / "picture.mhd", "", test::pngSignature());
    test::expectInputError(dir / "picture.mhd", "is not a MetaImage file");
    std::mt19937 rng(11);
    std::vector<unsigned char> noise(2048);
    for (auto& b : noise) b = static_cast<unsigned char>(rng());
    writeFile(dir / "noise.mha", "", noise);
    test::expectInputError(dir / "noise.mha", "is not a MetaImage file");
}

TEST(MetaImageErrors, VectorVoxelsAndUnknownType) {
    const auto dir = test::scratchDir();
    writeFile(dir / "rgb.raw", "", encode(std::vector<float>(3 * 60, 7.0f), ScalarType::UInt8));
    writeFile(dir / "rgb.mhd",
              mhdHeader("MET_UCHAR", false, "rgb.raw", "ElementNumberOfChannels = 3\n"));
    test::expectInputError(dir / "rgb.mhd", "3-component");
    writeFile(dir / "odd.raw", "", encode(ramp(kDims), ScalarType::UInt8));
    writeFile(dir / "odd.mhd", mhdHeader("MET_QUATERNION", false, "odd.raw"));
    test::expectInputError(dir / "odd.mhd", "unsupported MetaImage ElementType 'MET_QUATERNION'");
}

}  // namespace
}  // namespace tfs
