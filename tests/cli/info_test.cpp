// `tfstudio-cli info` on volumes written by the test, and the volume bad-input contract.
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace tfs::test {
namespace {

using InfoTest = CliTest;

std::string g6(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

TEST_F(InfoTest, PrintsDimsSpacingAndRange) {
    const Volume v = tfs::test::sphere(24, 7.2, 1000.0f, 0.0f, {1.5, 1, 2});
    const auto header = writeNhdr(dir_, "sphere", v);
    const auto range = valueRange(v);
    const RunResult r = run("info " + quote(header));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("24 x 24 x 24 (13824 voxels)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1.5 x 1 x 2 mm"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(g6(range[0]) + " .. " + g6(range[1])), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("float"), std::string::npos) << r.out;
}

TEST_F(InfoTest, JsonParsesWithDimsSpacingAndRange) {
    Volume v = tfs::test::sphere(20, 6.0, 800.0f, -200.0f, {0.5, 0.75, 1.25});
    // Non-cubic dims catch a swapped axis: drop the last four slices.
    v.dims[2] = 16;
    v.data.resize(v.voxelCount());
    const auto header = writeNhdr(dir_, "box", v);
    const auto range = valueRange(v);
    const RunResult r = run("info --json " + quote(header));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;
    EXPECT_EQ(j["dims"], nlohmann::json({20, 20, 16}));
    EXPECT_DOUBLE_EQ(j["spacing"][0].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(j["spacing"][1].get<double>(), 0.75);
    EXPECT_DOUBLE_EQ(j["spacing"][2].get<double>(), 1.25);
    // Values pass through float32 unchanged: exact.
    EXPECT_EQ(j["min"].get<float>(), range[0]);
    EXPECT_EQ(j["max"].get<float>(), range[1]);
    EXPECT_FLOAT_EQ(range[0], -200.0f);
    EXPECT_FLOAT_EQ(range[1], 800.0f);
    EXPECT_EQ(j["type"], "float32");
    std::size_t total = 0;
    for (const auto& c : j["histogram"]["counts"]) total += c.get<std::size_t>();
    EXPECT_EQ(total, v.voxelCount());
}

TEST_F(InfoTest, RawLayoutFromFlags) {
    // 6 x 5 x 4 uint16 big-endian ramp: value = index, so min 0 and max 119.
    std::string bytes;
    for (int i = 0; i < 120; ++i) {
        bytes.push_back(0);
        bytes.push_back(static_cast<char>(i));
    }
    const auto path = dir_ / "ramp.bin";
    writeText(path, bytes);
    const RunResult r =
        run("info --json " + quote(path) + " --raw-dims 6,5,4 --raw-type uint16 --raw-endian big");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["dims"], nlohmann::json({6, 5, 4}));
    EXPECT_EQ(j["min"].get<double>(), 0.0);
    EXPECT_EQ(j["max"].get<double>(), 119.0);
}

TEST_F(InfoTest, MissingVolume) {
    const auto path = dir_ / "nope.nhdr";
    expectBadInput(run("info " + quote(path)), path.string());
}

TEST_F(InfoTest, TruncatedData) {
    const auto header = sphere();
    const auto raw = dir_ / "sphere.raw";
    fs::resize_file(raw, fs::file_size(raw) - 100);
    expectBadInput(run("info " + quote(header)), "sphere.raw");
}

TEST_F(InfoTest, HeaderDimsDoNotMatchDataSize) {
    const auto header =
        writeNhdr(dir_, "big", tfs::test::sphere(24, 7.0), "24 24 30");  // data holds 24 slices
    expectBadInput(run("info " + quote(header)), "big");
}

TEST_F(InfoTest, UnknownNrrdType) {
    const auto header = writeNhdr(dir_, "odd", tfs::test::sphere(24, 7.0), "", "complex");
    expectBadInput(run("info " + quote(header)), header.string());
}

TEST_F(InfoTest, NanVoxel) {
    Volume v = tfs::test::sphere(24, 7.0);
    v.data[100] = std::numeric_limits<float>::quiet_NaN();
    const auto header = writeNhdr(dir_, "nan", v);
    expectBadInput(run("info " + quote(header)), "nan");
}

// A file that is not what its extension says must not reach a VTK reader that crashes or prints
// multi-line warnings.
TEST_F(InfoTest, MislabelledFiles) {
    for (const char* name :
         {"text.nrrd", "text.nii", "text.nii.gz", "text.mha", "text.vti", "empty.nrrd"}) {
        SCOPED_TRACE(name);
        const auto path = dir_ / name;
        writeText(path,
                  std::string(name).rfind("empty", 0) == 0
                      ? ""
                      : "this is not a volume\nat all, just some text\n" + std::string(400, 'x'));
        expectBadInput(run("info " + quote(path)), path.string());
    }
}

TEST_F(InfoTest, UnknownExtension) {
    const auto path = dir_ / "volume.xyz";
    writeText(path, std::string(64, '\0'));
    expectBadInput(run("info " + quote(path)), path.string());
}

TEST_F(InfoTest, FolderWithoutDicom) {
    fs::create_directories(dir_ / "series");
    writeText(dir_ / "series" / "readme.txt", "no slices here\n");
    expectBadInput(run("info " + quote(dir_ / "series")), "series");
}

TEST_F(InfoTest, RawSizeMismatchBothWays) {
    const auto path = dir_ / "cube.raw";
    writeText(path, std::string(1000, '\1'));
    expectBadInput(run("info " + quote(path) + " --raw-dims 10,10,11"), path.string());
    expectBadInput(run("info " + quote(path) + " --raw-dims 10,10,9"), path.string());
    EXPECT_EQ(run("info " + quote(path) + " --raw-dims 10,10,10").exitCode, 0);
}

TEST_F(InfoTest, BadRawFlags) {
    const auto path = dir_ / "cube.raw";
    writeText(path, std::string(1000, '\1'));
    expectBadInput(run("info " + quote(path) + " --raw-dims 10,10,10 --raw-type complex"),
                   "--raw-type");
    expectBadInput(run("info " + quote(path) + " --raw-dims 10,10"), "--raw-dims");
    expectBadInput(run("info " + quote(path) + " --raw-dims 10,0,10"), "--raw-dims");
    expectBadInput(run("info " + quote(path) + " --raw-dims 10,10,10 --raw-endian middle"),
                   "--raw-endian");
}

}  // namespace
}  // namespace tfs::test
