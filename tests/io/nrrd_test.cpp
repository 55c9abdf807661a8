#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "io_test_files.h"
#include "test_paths.h"
#include "tfs/io/volume_io.h"

namespace tfs {
namespace {

using test::encode;
using test::nrrdHeader;
using test::ramp;
using test::rampValue;
using test::writeFile;

const std::array<int, 3> kDims{5, 4, 3};

TEST(Nrrd, AttachedRawLittleEndianInt16KeepsValuesAndSpacings) {
    const auto path = test::scratchDir() / "ramp.nrrd";
    writeFile(path,
              nrrdHeader({"type: short", "dimension: 3", "sizes: 5 4 3", "endian: little",
                          "encoding: raw", "spacings: 0.5 0.75 2"}) +
                  "\n",
              encode(ramp(kDims, -300.0f), ScalarType::Int16, false));
    const Volume v = loadVolume(path);
    EXPECT_EQ(v.dims, kDims);
    EXPECT_DOUBLE_EQ(v.spacing[0], 0.5);
    EXPECT_DOUBLE_EQ(v.spacing[1], 0.75);
    EXPECT_DOUBLE_EQ(v.spacing[2], 2.0);
    EXPECT_EQ(v.sourceType, ScalarType::Int16);
    EXPECT_EQ(v.source, path.string());
    EXPECT_EQ(
        test::countMismatches(v, [](int i, int j, int k) { return rampValue(i, j, k, -300); }), 0);
}

TEST(Nrrd, BigEndianUInt16WithSpaceDirectionsAndOrigin) {
    const auto path = test::scratchDir() / "be.nrrd";
    writeFile(path,
              nrrdHeader({"type: unsigned short int", "dimension: 3", "sizes: 5 4 3", "endian: big",
                          "encoding: raw", "space: left-posterior-superior",
                          "space directions: (0.5,0,0) (0,0.75,0) (0,0,2.5)",
                          "space origin: (10,-20,30.5)", "kinds: domain domain domain"}) +
                  "\n",
              encode(ramp(kDims, 1000.0f), ScalarType::UInt16, true));
    const Volume v = loadVolume(path);
    EXPECT_EQ(v.dims, kDims);
    EXPECT_DOUBLE_EQ(v.spacing[0], 0.5);
    EXPECT_DOUBLE_EQ(v.spacing[1], 0.75);
    EXPECT_DOUBLE_EQ(v.spacing[2], 2.5);
    EXPECT_DOUBLE_EQ(v.origin[0], 10.0);
    EXPECT_DOUBLE_EQ(v.origin[1], -20.0);
    EXPECT_DOUBLE_EQ(v.origin[2], 30.5);
    EXPECT_EQ(v.sourceType, ScalarType::UInt16);
    EXPECT_EQ(
        test::countMismatches(v, [](int i, int j, int k) { return rampValue(i, j, k, 1000); }), 0);
}

// vtkNrrdReader would take this fastest axis of 3 samples for RGB components.
TEST(Nrrd, FastestAxisOfThreeIsSpatialNotComponents) {
    const std::array<int, 3> dims{3, 6, 4};
    const auto dir = test::scratchDir();
    for (const std::string kinds : {"", "kinds: domain domain domain"}) {
        const auto path = dir / (kinds.empty() ? "plain.nrrd" : "kinds.nrrd");
        std::string header = nrrdHeader(
            {"type: uchar", "dimension: 3", "sizes: 3 6 4", "encoding: raw", "spacings: 1 2 3"});
        if (!kinds.empty()) header += kinds + "\n";
        writeFile(path, header + "\n", encode(ramp(dims), ScalarType::UInt8));
        const Volume v = loadVolume(path);
        EXPECT_EQ(v.dims, dims) << kinds;
        EXPECT_DOUBLE_EQ(v.spacing[2], 3.0);
        EXPECT_EQ(test::countMismatches(v, [](int i, int j, int k) { return rampValue(i, j, k); }),
                  0);
    }
}

TEST(Nrrd, DetachedGzipFloat32) {
    const auto dir = test::scratchDir();
    writeFile(dir / "data.raw.gz", "",
              test::gzip(encode(ramp(kDims, 0.25f), ScalarType::Float32, false)));
    writeFile(dir / "head.nhdr",
              nrrdHeader({"type: float", "dimension: 3", "sizes: 5 4 3", "endian: little",
                          "encoding: gzip", "spacings: 1 1 1.5", "data file: data.raw.gz"}));
    const Volume v = loadVolume(dir / "head.nhdr");
    EXPECT_EQ(v.dims, kDims);
    EXPECT_DOUBLE_EQ(v.spacing[2], 1.5);
    EXPECT_EQ(v.sourceType, ScalarType::Float32);
    EXPECT_EQ(
        test::countMismatches(v, [](int i, int j, int k) { return rampValue(i, j, k, 0.25f); }), 0);
}

TEST(Nrrd, DetachedRawBigEndianInt16AndAttachedGzipUInt8) {
    const auto dir = test::scratchDir();
    writeFile(dir / "be.raw", "", encode(ramp(kDims, -500.0f), ScalarType::Int16, true));
    writeFile(dir / "be.nhdr", nrrdHeader({"type: int16", "dimension: 3", "sizes: 5 4 3",
                                           "endian: big", "encoding: raw", "datafile: be.raw"}));
    const Volume a = loadVolume(dir / "be.nhdr");
    EXPECT_EQ(
        test::countMismatches(a, [](int i, int j, int k) { return rampValue(i, j, k, -500); }), 0);

    writeFile(dir / "u8.nrrd",
              nrrdHeader({"type: uint8", "dimension: 3", "sizes: 5 4 3", "encoding: gzip"}) + "\n",
              test::gzip(encode(ramp(kDims), ScalarType::UInt8)));
    const Volume b = loadVolume(dir / "u8.nrrd");
    EXPECT_EQ(b.sourceType, ScalarType::UInt8);
    EXPECT_EQ(test::countMismatches(b, [](int i, int j, int k) { return rampValue(i, j, k); }), 0);
}

// Every scalar type, both byte orders, raw and gzip.
class NrrdTypes : public ::testing::TestWithParam<std::tuple<ScalarType, bool, bool>> {};

TEST_P(NrrdTypes, RoundTripsEveryVoxel) {
    const auto [type, bigEndian, gzipped] = GetParam();
    const bool isSigned = type == ScalarType::Int8 || type == ScalarType::Int16 ||
                          type == ScalarType::Int32 || type == ScalarType::Float32 ||
                          type == ScalarType::Float64;
    const float offset = isSigned ? -100.0f : 0.0f;
    const std::array<int, 3> dims{3, 4, 2};  // values stay within int8 and uint8
    auto bytes = encode(ramp(dims, offset), type, bigEndian);
    if (gzipped) bytes = test::gzip(bytes);
    const auto path = test::scratchDir() / "t.nrrd";
    writeFile(path,
              nrrdHeader({std::string("type: ") + toString(type), "dimension: 3", "sizes: 3 4 2",
                          std::string("endian: ") + (bigEndian ? "big" : "little"),
                          std::string("encoding: ") + (gzipped ? "gzip" : "raw")}) +
                  "\n",
              bytes);
    const Volume v = loadVolume(path);
    EXPECT_EQ(v.sourceType, type);
    EXPECT_EQ(
        test::countMismatches(v, [&](int i, int j, int k) { return rampValue(i, j, k, offset); }),
        0);
}

INSTANTIATE_TEST_SUITE_P(
    AllTypes, NrrdTypes,
    ::testing::Combine(::testing::Values(ScalarType::UInt8, ScalarType::Int8, ScalarType::UInt16,
                                         ScalarType::Int16, ScalarType::UInt32, ScalarType::Int32,
                                         ScalarType::Float32, ScalarType::Float64),
                       ::testing::Bool(), ::testing::Bool()));

TEST(Nrrd, SizeOneAxesAreDroppedAndTwoDImagesLoad) {
    const auto dir = test::scratchDir();
    writeFile(dir / "4d.nrrd",
              nrrdHeader({"type: uint8", "dimension: 4", "sizes: 1 5 4 3",
                          "kinds: scalar domain domain domain", "encoding: raw"}) +
                  "\n",
              encode(ramp(kDims), ScalarType::UInt8));
    const Volume a = loadVolume(dir / "4d.nrrd");
    EXPECT_EQ(a.dims, kDims);
    EXPECT_EQ(test::countMismatches(a, [](int i, int j, int k) { return rampValue(i, j, k); }), 0);

    writeFile(dir / "2d.nrrd",
              nrrdHeader({"type: uint8", "dimension: 2", "sizes: 5 4", "encoding: raw"}) + "\n",
              encode(ramp({5, 4, 1}), ScalarType::UInt8));
    const Volume b = loadVolume(dir / "2d.nrrd");
    EXPECT_EQ(b.dims, (std::array<int, 3>{5, 4, 1}));
}

TEST(Nrrd, ByteSkipLineSkipAndAscii) {
    const auto dir = test::scratchDir();
    const auto data = encode(ramp(kDims), ScalarType::UInt16, false);
    // byte skip -1: the data are the last bytes of the file, whatever precedes them.
    writeFile(dir / "tail.raw", "some preamble of unknown length", data);
    writeFile(dir / "tail.nhdr",
              nrrdHeader({"type: uint16", "dimension: 3", "sizes: 5 4 3", "endian: little",
                          "encoding: raw", "byte skip: -1", "data file: ./tail.raw"}));
    EXPECT_EQ(test::countMismatches(loadVolume(dir / "tail.nhdr"),
                                    [](int i, int j, int k) { return rampValue(i, j, k); }),
              0);

    writeFile(dir / "lines.raw", "line one\nline two\nxyz", data);
    writeFile(dir / "lines.nhdr", nrrdHeader({"type: uint16", "dimension: 3", "sizes: 5 4 3",
                                              "endian: little", "encoding: raw", "line skip: 2",
                                              "byte skip: 3", "data file: lines.raw"}));
    EXPECT_EQ(test::countMismatches(loadVolume(dir / "lines.nhdr"),
                                    [](int i, int j, int k) { return rampValue(i, j, k); }),
              0);

    std::string text;
    for (float v : ramp(kDims, -2.5f)) text += std::to_string(v) + (text.size() % 7 ? " " : "\n");
    writeFile(dir / "ascii.nrrd",
              nrrdHeader({"type: float", "dimension: 3", "sizes: 5 4 3", "encoding: ascii"}) +
                  "\n" + text);
    EXPECT_EQ(test::countMismatches(loadVolume(dir / "ascii.nrrd"),
                                    [](int i, int j, int k) { return rampValue(i, j, k, -2.5f); }),
              0);
}

// ---- bad input: each throws one InputError line naming the file ----

TEST(NrrdErrors, TruncatedAttachedData) {
    const auto path = test::scratchDir() / "short.nrrd";
    auto bytes = encode(ramp(kDims), ScalarType::Int16);
    bytes.resize(bytes.size() - 7);
    writeFile(path,
              nrrdHeader({"type: short", "dimension: 3", "sizes: 5 4 3", "endian: little",
                          "encoding: raw"}) +
                  "\n",
              bytes);
    test::expectInputError(path, "holds 113 bytes");
}

TEST(NrrdErrors, DetachedDataLargerThanDimsSay) {
    const auto dir = test::scratchDir();
    writeFile(dir / "big.raw", "", encode(ramp({5, 4, 4}), ScalarType::UInt8));
    writeFile(dir / "big.nhdr", nrrdHeader({"type: uint8", "dimension: 3", "sizes: 5 4 3",
                                            "encoding: raw", "data file: big.raw"}));
    test::expectInputError(dir / "big.nhdr",
                           "big.raw: holds 80 bytes, dimensions and type need 60");
}

TEST(NrrdErrors, MissingDataFile) {
    const auto dir = test::scratchDir();
    writeFile(dir / "lost.nhdr", nrrdHeader({"type: uint8", "dimension: 3", "sizes: 5 4 3",
                                             "encoding: raw", "data file: nowhere.raw"}));
    test::expectInputError(dir / "lost.nhdr", "nowhere.raw: file not found");
}

TEST(NrrdErrors, PngRenamedAndGarbage) {
    const auto dir = test::scratchDir();
    writeFile(dir / "picture.nrrd", "", test::pngSignature());
    test::expectInputError(dir / "picture.nrrd", "is not a NRRD file");
    std::mt19937 rng(7);
    std::vector<unsigned char> noise(4096);
    for (auto& b : noise) b = static_cast<unsigned char>(rng());
    writeFile(dir / "noise.nhdr", "", noise);
    test::expectInputError(dir / "noise.nhdr", "is not a NRRD file");
}

TEST(NrrdErrors, UnknownAndUnsupportedTypesAndEncodings) {
    const auto dir = test::scratchDir();
    writeFile(
        dir / "q.nrrd",
        nrrdHeader({"type: quaternion", "dimension: 3", "sizes: 5 4 3", "encoding: raw"}) + "\n");
    test::expectInputError(dir / "q.nrrd", "unknown NRRD type 'quaternion'");
    writeFile(dir / "l.nrrd",
              nrrdHeader({"type: int64", "dimension: 3", "sizes: 5 4 3", "encoding: raw"}) + "\n");
    test::expectInputError(dir / "l.nrrd", "unsupported NRRD type 'int64'");
    writeFile(
        dir / "b.nrrd",
        nrrdHeader({"type: uint8", "dimension: 3", "sizes: 5 4 3", "encoding: bzip2"}) + "\n");
    test::expectInputError(dir / "b.nrrd", "unsupported NRRD encoding 'bzip2'");
    writeFile(dir / "s.nrrd", nrrdHeader({"type: uint8", "dimension: 3", "encoding: raw"}) + "\n");
    test::expectInputError(dir / "s.nrrd", "lacks the 'sizes' field");
}

TEST(NrrdErrors, VectorAndFourDData) {
    const auto dir = test::scratchDir();
    const auto bytes = encode(std::vector<float>(3 * 60, 1.0f), ScalarType::UInt8);
    writeFile(dir / "rgb.nrrd",
              nrrdHeader({"type: uint8", "dimension: 4", "sizes: 3 5 4 3",
                          "kinds: RGB-color domain domain domain", "encoding: raw"}) +
                  "\n",
              bytes);
    test::expectInputError(dir / "rgb.nrrd", "3-component (rgb-color) voxels");
    writeFile(dir / "vec.nrrd",
              nrrdHeader({"type: uint8", "dimension: 4", "sizes: 3 5 4 3",
                          "space directions: none (1,0,0) (0,1,0) (0,0,1)", "encoding: raw"}) +
                  "\n",
              bytes);
    test::expectInputError(dir / "vec.nrrd", "3-component (vector) voxels");
    writeFile(dir / "time.nrrd",
              nrrdHeader({"type: uint8", "dimension: 4", "sizes: 5 4 3 3",
                          "kinds: domain domain domain time", "encoding: raw"}) +
                  "\n",
              bytes);
    test::expectInputError(dir / "time.nrrd", "4-D data");
}

TEST(NrrdErrors, TruncatedAndCorruptGzip) {
    const auto dir = test::scratchDir();
    auto packed = test::gzip(encode(ramp(kDims), ScalarType::UInt16));
    const std::string header = nrrdHeader({"type: uint16", "dimension: 3", "sizes: 5 4 3",
                                           "endian: little", "encoding: gzip"}) +
                               "\n";
    writeFile(dir / "cut.nrrd", header,
              std::vector<unsigned char>(packed.begin(), packed.begin() + packed.size() / 2));
    test::expectInputError(dir / "cut.nrrd", "gzip data ends after");
    auto broken = packed;
    for (std::size_t i = 12; i < broken.size() - 8; ++i) broken[i] ^= 0x5a;
    writeFile(dir / "bad.nrrd", header, broken);
    test::expectInputError(dir / "bad.nrrd", "gzip data");
    writeFile(dir / "long.nrrd",
              nrrdHeader({"type: uint16", "dimension: 3", "sizes: 5 4 2", "endian: little",
                          "encoding: gzip"}) +
                  "\n",
              packed);
    test::expectInputError(dir / "long.nrrd", "gzip data holds more than");
}

TEST(NrrdErrors, NonFiniteFloatData) {
    auto values = ramp(kDims);
    values[17] = std::numeric_limits<float>::quiet_NaN();
    const auto path = test::scratchDir() / "nan.nrrd";
    writeFile(path,
              nrrdHeader({"type: float", "dimension: 3", "sizes: 5 4 3", "endian: little",
                          "encoding: raw"}) +
                  "\n",
              encode(values, ScalarType::Float32));
    test::expectInputError(path, "NaN");
}

}  // namespace
}  // namespace tfs
