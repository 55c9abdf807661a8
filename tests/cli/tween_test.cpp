// `tfstudio-cli tween` and `compare` end to end on a tiny sphere (48 px, a GA of a few
// generations): the files they write, the metrics' fields, the cache, even pacing, and the
// bad-input contract for projects and flags.
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace tfs::test {
namespace {

using nlohmann::json;

class TweenCliTest : public SphereCliTest {
  protected:
    static json project(const std::string& method = "linear", int frames = 4) {
        return {{"version", 1},
                {"volume", "sphere.nhdr"},
                {"camera", {{"azimuth", 30}, {"elevation", 15}, {"zoom", 1.0}}},
                {"size", {48, 48}},
                {"fps", 10},
                {"keyframes",
                 {{{"tf", "a.json"}, {"hold", 0.5}, {"role", "context"}},
                  {{"tf", "b.json"}, {"hold", 0.2}, {"role", "focus"}}}},
                {"segments", {{{"method", method}, {"frames", frames}}}},
                {"fisheye", {{"focus", 1}, {"distortion", 2.0}}}};
    }

    fs::path writeProject(const json& j, const std::string& name = "project.json") {
        writeText(dir_ / name, j.dump(2));
        return dir_ / name;
    }

    static json readJson(const fs::path& path) { return json::parse(readText(path)); }

    static constexpr const char* kTinyGa = " --generations 2 --population 8 --seed 2";
};

// Issue 12: a similarity tween tells its progress per in-between (a log gets one line each,
// with an ETA once the first is solved); --quiet says nothing.
TEST_F(TweenCliTest, SimilarityTweenReportsEachInBetweenWithAnEta) {
    const fs::path file = writeProject(project("similarity", 4));
    const RunResult r =
        run("tween " + quote(file) + " -o " + quote(dir_ / "out") + " --no-cache" + kTinyGa);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (int i = 1; i <= 3; ++i)
        EXPECT_NE(r.err.find("tween: " + std::to_string(i) + "/3 in-betweens solved"),
                  std::string::npos)
            << r.err;
    EXPECT_NE(r.err.find("100 %"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("ETA 0 s"), std::string::npos) << r.err;
    EXPECT_EQ(lineCount(r.err), 3) << r.err;
    const RunResult quiet =
        run("tween " + quote(file) + " -o " + quote(dir_ / "quiet") + " --no-cache -q" + kTinyGa);
    ASSERT_EQ(quiet.exitCode, 0) << quiet.err;
    EXPECT_EQ(quiet.err, "");
}

TEST_F(TweenCliTest, LinearTweenWritesFramesTfsDurationsAndMetrics) {
    const fs::path out = dir_ / "out";
    const RunResult r = run("tween " + quote(writeProject(project())) + " -o " + quote(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("5 frames"), std::string::npos) << r.out;
    for (const char* name : {"frame_0000.png", "frame_0004.png", "frame_0002.tf.json",
                             "durations.json", "metrics.json", "similarity.png"})
        EXPECT_TRUE(fs::exists(out / name)) << name;
    EXPECT_FALSE(fs::exists(out / "frame_0005.png"));
    const json d = readJson(out / "durations.json");
    ASSERT_EQ(d.at("durations").size(), 5u);
    // 5 frames of 0.1 s plus the holds 0.5 and 0.2; the fisheye keeps the total.
    EXPECT_NEAR(d.at("total").get<double>(), 1.2, 1e-9);
    const json m = readJson(out / "metrics.json");
    EXPECT_GE(m.at("non_uniformity").get<double>(), 0.0);
    ASSERT_EQ(m.at("frames").size(), 5u);
    const json& mid = m.at("frames")[2];
    EXPECT_NEAR(mid.at("ideal_next").get<double>(), 0.5, 1e-12);
    EXPECT_NEAR(mid.at("target_next").get<double>(), 0.5, 1e-12);  // linear: the ideal ramp
    for (const char* field : {"s_prev_keyframe", "s_next_keyframe", "lab_change"})
        EXPECT_TRUE(mid.at(field).is_number()) << field;
    EXPECT_NEAR(m.at("frames")[0].at("s_prev_keyframe").get<double>(), 1.0, 1e-12);
    EXPECT_FALSE(m.at("segments")[0].at("paced").get<bool>());
    EXPECT_TRUE(tempLeftovers(out).empty());
}

TEST_F(TweenCliTest, EvenPacingReTimesTheFrames) {
    const fs::path proj = writeProject(project("linear", 5));
    const RunResult plain = run("tween " + quote(proj) + " -o " + quote(dir_ / "alpha"));
    const RunResult even =
        run("tween " + quote(proj) + " -o " + quote(dir_ / "even") + " --pace even");
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    ASSERT_EQ(even.exitCode, 0) << even.err;
    const json a = readJson(dir_ / "alpha" / "metrics.json");
    const json e = readJson(dir_ / "even" / "metrics.json");
    const json& seg = e.at("segments")[0];
    EXPECT_TRUE(seg.at("paced").get<bool>());
    EXPECT_NEAR(seg.at("pace_cv_before").get<double>(), a.at("non_uniformity").get<double>(), 1e-9);
    EXPECT_LE(e.at("non_uniformity").get<double>(), a.at("non_uniformity").get<double>());
    EXPECT_EQ(e.at("frames")[1].at("note"), "paced");
    const RunResult mono = run("tween " + quote(proj) + " -o " + quote(dir_ / "mono") +
                               " --pace even --monotone-pacing");
    ASSERT_EQ(mono.exitCode, 0) << mono.err;
    EXPECT_TRUE(readJson(dir_ / "mono" / "metrics.json").at("monotone").get<bool>());
}

TEST_F(TweenCliTest, SimilarityTweenIsCachedOnASecondRun) {
    const fs::path proj = writeProject(project("similarity", 3));
    const fs::path out = dir_ / "sim";
    const RunResult first = run("tween " + quote(proj) + " -o " + quote(out) + kTinyGa);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    const json m1 = readJson(out / "metrics.json");
    EXPECT_FALSE(m1.at("segments")[0].at("cache_hit").get<bool>());
    EXPECT_TRUE(m1.at("segments")[0].at("floor_prev").is_number());
    EXPECT_EQ(m1.at("frames")[1].at("note").get<std::string>().substr(0, 4), "solv");
    EXPECT_TRUE(m1.at("mean_target_error").is_number());
    const RunResult second = run("tween " + quote(proj) + " -o " + quote(out) + kTinyGa);
    ASSERT_EQ(second.exitCode, 0) << second.err;
    const json m2 = readJson(out / "metrics.json");
    EXPECT_TRUE(m2.at("segments")[0].at("cache_hit").get<bool>());
    EXPECT_EQ(m2.at("frames"), m1.at("frames"));
}

TEST_F(TweenCliTest, OtTweenMovesTheOpacity) {
    const fs::path out = dir_ / "ot";
    const RunResult r =
        run("tween " + quote(writeProject(project())) + " -o " + quote(out) + " --method ot");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json m = readJson(out / "metrics.json");
    ASSERT_EQ(m.at("frames").size(), 5u);
    EXPECT_NEAR(m.at("frames")[2].at("target_next").get<double>(), 0.5, 1e-12);  // ideal ramp
    // The in-between is not the linear mix: a's opacity has moved, not faded.
    const RunResult lin = run("tween " + quote(writeProject(project())) + " -o " +
                              quote(dir_ / "lin") + " --method linear");
    ASSERT_EQ(lin.exitCode, 0) << lin.err;
    EXPECT_NE(readText(out / "frame_0002.tf.json"), readText(dir_ / "lin" / "frame_0002.tf.json"));
    EXPECT_EQ(readText(out / "frame_0000.tf.json"), readText(dir_ / "lin" / "frame_0000.tf.json"));
}

/// The width of an MP4's first track (its 'tkhd' box; the CLI tests do not link libav).
int mp4Width(const fs::path& path) {
    const std::string bytes = readText(path);
    const std::size_t at = bytes.find("tkhd");
    if (at == std::string::npos || at + 100 > bytes.size()) return -1;
    const bool wide = bytes[at + 4] == 1;             // version 1: 64-bit times
    const std::size_t w = at + 4 + (wide ? 88 : 76);  // after the type, flags, times, matrix
    auto byte = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
    return (byte(w) << 8) | byte(w + 1);  // 16.16 fixed point: the integer part
}

TEST_F(TweenCliTest, CompareWritesAllThreeMethodsThePlotAndThreeColumns) {
    const fs::path out = dir_ / "cmp";
    const RunResult r = run("compare " + quote(writeProject(project("similarity", 3))) + " -o " +
                            quote(out) + kTinyGa);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* name : {"linear/metrics.json", "ot/metrics.json", "similarity/metrics.json",
                             "linear/frame_0003.png", "ot/frame_0003.png",
                             "similarity/frame_0003.png", "change.png", "comparison.mp4"})
        EXPECT_TRUE(fs::exists(out / name)) << name;
    const json c = readJson(out / "compare.json");
    for (const char* method : {"linear", "ot", "similarity"}) {
        EXPECT_TRUE(c.at(method).at("non_uniformity").is_number()) << method;
        EXPECT_TRUE(c.at(method).at("mean_target_error").is_number()) << method;
    }
    for (const char* method : {"linear ", "ot ", "similarity "})
        EXPECT_NE(r.out.find(method), std::string::npos) << r.out;
    // Three 48 px panels 8 px apart.
    EXPECT_EQ(mp4Width(out / "comparison.mp4"), 3 * 48 + 2 * 8);
}

TEST_F(TweenCliTest, BadProjectsAndFlagsAreOneLineErrors) {
    const fs::path out = dir_ / "bad";
    auto tween = [&](const json& j, const std::string& extra = "") {
        return run("tween " + quote(writeProject(j)) + " -o " + quote(out) + extra);
    };
    json lod = project();
    lod["lod"] = {{{"merge", {0, 5}}, {"votes", {0.5, 0.5}}}};
    expectBadInput(tween(lod), "lod[0].merge", out / "metrics.json");
    json fisheye = project();
    fisheye["fisheye"]["focus"] = 7;
    expectBadInput(tween(fisheye), "fisheye.focus", out / "metrics.json");
    expectBadInput(tween(project("linear", 0)), "segments[0].frames", out / "metrics.json");
    json missing = project();
    missing["keyframes"][1]["tf"] = "missing.json";
    expectBadInput(tween(missing), "missing.json", out / "metrics.json");
    json newer = project();
    newer["version"] = 99;
    expectBadInput(tween(newer), "newer", out / "metrics.json");
    expectBadInput(tween(project(), " --pace bogus"), "--pace", out / "metrics.json");
    expectBadInput(tween(project(), " --method cubic"), "--method", out / "metrics.json");
    const RunResult cubic = tween(project(), " --method cubic");
    EXPECT_NE(cubic.err.find("linear, ot or similarity"), std::string::npos) << cubic.err;
    json unknown = project();
    unknown["segments"][0]["method"] = "spline";
    expectBadInput(tween(unknown), "segments[0].method", out / "metrics.json");
    expectBadInput(
        run("compare " + quote(writeProject(project("linear", 0))) + " -o " + quote(out)), "frames",
        out / "compare.json");
}

}  // namespace
}  // namespace tfs::test
