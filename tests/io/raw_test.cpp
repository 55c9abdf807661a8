#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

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

TEST(Raw, LayoutGivesDimsTypeEndiannessSpacingAndHeaderSkip) {
    const auto dir = test::scratchDir();
    writeFile(dir / "be.bin", std::string(32, 'h'),
              encode(ramp(kDims, -700.0f), ScalarType::Int16, true));
    RawLayout layout;
    layout.dims = kDims;
    layout.type = ScalarType::Int16;
    layout.bigEndian = true;
    layout.spacing = {0.9, 0.8, 2.0};
    layout.headerBytes = 32;
    const Volume v = loadVolume(dir / "be.bin", layout);
    EXPECT_EQ(v.dims, kDims);
    EXPECT_EQ(v.spacing, layout.spacing);
    EXPECT_EQ(v.sourceType, ScalarType::Int16);
    EXPECT_EQ(v.source, (dir / "be.bin").string());
    EXPECT_EQ(
        test::countMismatches(v, [](int i, int j, int k) { return rampValue(i, j, k, -700); }), 0);

    // Whatever the extension: a .nrrd name does not override an explicit layout.
    writeFile(dir / "le.nrrd", "", encode(ramp(kDims, 0.5f), ScalarType::Float32, false));
    layout = RawLayout{kDims, ScalarType::Float32, false, {1, 1, 1}, 0};
    EXPECT_EQ(test::countMismatches(loadVolume(dir / "le.nrrd", layout),
                                    [](int i, int j, int k) { return rampValue(i, j, k, 0.5f); }),
              0);
}

TEST(RawErrors, SizeMismatchMissingFileAndNoLayout) {
    const auto dir = test::scratchDir();
    writeFile(dir / "v.raw", "", encode(ramp(kDims), ScalarType::UInt16));
    RawLayout layout{{5, 4, 4}, ScalarType::UInt16, false, {1, 1, 1}, 0};
    test::expectInputError(dir / "v.raw", "holds 120 bytes, dimensions and type need 160 bytes",
                           layout);
    layout.dims = {5, 4, 2};  // too small a layout is as wrong as too large
    test::expectInputError(dir / "v.raw", "holds 120 bytes", layout);
    layout.dims = {5, 0, 3};
    test::expectInputError(dir / "v.raw", "dimensions must be positive", layout);
    layout.dims = kDims;
    layout.headerBytes = 8;
    test::expectInputError(dir / "v.raw", "after 8 bytes of header", layout);
    test::expectInputError(dir / "absent.raw", "file not found", layout);
    test::expectInputError(dir / "v.raw", "needs a layout");
}

TEST(RawErrors, NonFiniteFloats) {
    auto values = ramp(kDims);
    values[3] = INFINITY;
    const auto path = test::scratchDir() / "inf.raw";
    writeFile(path, "", encode(values, ScalarType::Float32));
    test::expectInputError(path, "infinite",
                           RawLayout{kDims, ScalarType::Float32, false, {1, 1, 1}, 0});
}

// The InVesalius export of a head CT that `./tfs.sh samples` extracts from Debian's
// invesalius-examples: int16 LE, 256 x 256 x 108, 0.957 x 0.957 x 1.5 mm.
std::filesystem::path sampleCt() {
    const auto path = test::sourceDir() / "samples/data/ct-head.raw";
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec) ? path : std::filesystem::path{};
}

TEST(RealData, InVesaliusCtThroughDetachedNrrdHeader) {
    const auto data = sampleCt();
    if (data.empty())
        GTEST_SKIP() << "samples/data/ct-head.raw not present (./tfs.sh samples makes it)";
    const auto header = test::scratchDir() / "ct.nhdr";
    writeFile(header,
              test::nrrdHeader({"type: int16", "dimension: 3", "sizes: 256 256 108",
                                "endian: little", "encoding: raw", "spacings: 0.957 0.957 1.5",
                                "data file: " + data.string()}));
    const auto start = std::chrono::steady_clock::now();
    const Volume v = loadVolume(header);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("[ info     ] InVesalius CT via .nhdr loaded in %.1f ms\n", ms);
    EXPECT_EQ(v.dims, (std::array<int, 3>{256, 256, 108}));
    EXPECT_DOUBLE_EQ(v.spacing[0], 0.957);
    EXPECT_DOUBLE_EQ(v.spacing[2], 1.5);
    const auto [lo, hi] = valueRange(v);
    // Air at about -1024 HU, dense bone or metal near 3000 HU.
    EXPECT_NEAR(lo, -1024.0f, 50.0f);
    EXPECT_NEAR(hi, 3033.0f, 100.0f);

    const Volume raw = loadVolume(
        data, RawLayout{{256, 256, 108}, ScalarType::Int16, false, {0.957, 0.957, 1.5}, 0});
    EXPECT_EQ(raw.data, v.data);
}

}  // namespace
}  // namespace tfs
