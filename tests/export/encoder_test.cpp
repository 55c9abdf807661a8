// Videos written by VideoEncoder, read back with the reader: containers, codecs, pixel formats,
// frame counts and timing per codec; quality; padding; and that failures leave no file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>

#include "test_frames.h"
#include "test_paths.h"
#include "tfs/core/error.h"
#include "tfs/export/video_encoder.h"
#include "tfs/export/video_reader.h"

namespace tfs::video {
namespace {
namespace fs = std::filesystem;
using test::psnr;
using test::shadedFrame;

EncoderSettings settingsFor(Codec codec, int w = 64, int h = 48, double fps = 10.0) {
    EncoderSettings s;
    s.codec = codec;
    s.width = w;
    s.height = h;
    s.fps = fps;
    s.threads = 1;
    return s;
}

fs::path encode(const fs::path& path, const EncoderSettings& s, const std::vector<double>& secs) {
    VideoEncoder enc(path, s);
    for (std::size_t i = 0; i < secs.size(); ++i)
        enc.add(shadedFrame(s.width, s.height, static_cast<int>(i)), secs[i]);
    enc.finish();
    return path;
}

std::vector<std::string> folderEntries(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename());
    return names;
}

struct Case {
    Codec codec;
    const char* container;
    const char* codecName;
    const char* pixelFormat;
    double minPsnr;
};

class EveryCodec : public ::testing::TestWithParam<Case> {};

TEST_P(EveryCodec, WritesTheRequestedStreamAndFramesThatMatchTheInput) {
    const Case c = GetParam();
    const fs::path path = test::scratchDir() / (std::string("out") + defaultExtension(c.codec));
    const std::vector<double> secs(5, 0.1);
    encode(path, settingsFor(c.codec), secs);
    const VideoInfo info = probeVideo(path);
    EXPECT_EQ(info.container, c.container);
    EXPECT_EQ(info.codec, c.codecName);
    EXPECT_EQ(info.pixelFormat, c.pixelFormat);
    EXPECT_EQ(info.width, 64);
    EXPECT_EQ(info.height, 48);
    EXPECT_EQ(info.frames, 5);
    EXPECT_NEAR(info.duration, 0.5, 1e-3);
    EXPECT_NEAR(info.fps, 10.0, 0.02);
    const auto frames = decodeFrames(path);
    ASSERT_EQ(frames.size(), 5u);
    for (int i = 0; i < 5; ++i)
        EXPECT_GE(psnr(shadedFrame(64, 48, i), frames[i]), c.minPsnr) << "frame " << i;
    for (const std::string& name : folderEntries(path.parent_path()))
        EXPECT_EQ(name, path.filename()) << "a temporary file was left behind";
}

INSTANTIATE_TEST_SUITE_P(
    Export, EveryCodec,
    ::testing::Values(Case{Codec::H264, "mp4", "h264", "yuv420p", 30.0},
                      Case{Codec::H265, "mp4", "hevc", "yuv420p", 30.0},
                      Case{Codec::VP9, "webm", "vp9", "yuv420p", 30.0},
                      Case{Codec::ProRes, "mov", "prores", "yuv422p10le", 32.0},
                      Case{Codec::Gif, "gif", "gif", "bgra", 28.0},
                      Case{Codec::PngSequence, "png-sequence", "png", "rgb24", 99.0}),
    [](const auto& info) { return std::string(toString(info.param.codec)); });

TEST(Encoder, H264AtCrf18KeepsARealisticImageAbove35Db) {
    EncoderSettings s = settingsFor(Codec::H264, 160, 120, 30.0);
    s.crf = 18;
    const fs::path path = encode(test::scratchDir() / "q.mp4", s, std::vector<double>(6, 1 / 30.0));
    const auto frames = decodeFrames(path);
    ASSERT_EQ(frames.size(), 6u);
    for (int i = 0; i < 6; ++i) EXPECT_GE(psnr(shadedFrame(160, 120, i), frames[i]), 35.0);
}

TEST(Encoder, PlaysWhileLoadingAndTagsHevcForApple) {
    const fs::path dir = test::scratchDir();
    const fs::path h264 = encode(dir / "a.mp4", settingsFor(Codec::H264), {0.1, 0.1});
    const std::string bytes =
        (std::stringstream() << std::ifstream(h264, std::ios::binary).rdbuf()).str();
    ASSERT_NE(bytes.find("mdat"), std::string::npos);
    EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));  // +faststart moved the index first
    EXPECT_EQ(probeVideo(h264).codecTag, "avc1");
    EXPECT_EQ(probeVideo(encode(dir / "b.mp4", settingsFor(Codec::H265), {0.1})).codecTag, "hvc1");
    EXPECT_EQ(probeVideo(encode(dir / "c.mov", settingsFor(Codec::ProRes), {0.1})).codecTag,
              "apch");
}

TEST(FrameRepeats, SumToTheRoundedTotalWithEveryPrefixWithinHalfAFrame) {
    const std::vector<double> secs(10, 0.02);  // 0.6 frames each at 30 fps
    const auto r = frameRepeats(secs, 30.0);
    EXPECT_EQ(r, (std::vector<int>{1, 0, 1, 0, 1, 1, 0, 1, 0, 1}));
    const std::vector<double> uneven{0.13, 0.07, 0.31, 0.002, 0.2, 1.0 / 3, 0.045};
    const auto u = frameRepeats(uneven, 24.0);
    double exact = 0.0;
    int sum = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
        exact += uneven[i] * 24.0;
        sum += u[i];
        EXPECT_LE(std::abs(sum - exact), 0.5 + 1e-9) << "prefix " << i;
        EXPECT_GE(u[i], 0);
    }
    EXPECT_EQ(sum, std::lround(exact));
}

TEST(Encoder, UnevenDurationsSumToTheTotalWithinOneFrame) {
    const std::vector<double> secs{0.13, 0.07, 0.31, 0.002, 0.2, 1.0 / 3};
    const double total = std::accumulate(secs.begin(), secs.end(), 0.0);
    const fs::path path = test::scratchDir() / "uneven.mp4";
    VideoEncoder enc(path, settingsFor(Codec::H264, 64, 48, 30.0));
    for (std::size_t i = 0; i < secs.size(); ++i) enc.add(shadedFrame(64, 48, int(i)), secs[i]);
    enc.finish();
    const auto repeats = frameRepeats(secs, 30.0);
    const int expected = std::accumulate(repeats.begin(), repeats.end(), 0);
    EXPECT_EQ(enc.framesWritten(), expected);
    const VideoInfo info = probeVideo(path);
    EXPECT_EQ(info.frames, expected);
    EXPECT_NEAR(info.duration, total, 1.0 / 30);
    EXPECT_NEAR(info.fps, 30.0, 0.01);
}

// Variable frame rate: each frame starts at the running sum of the durations before it.
class Vfr : public ::testing::TestWithParam<std::pair<Codec, double>> {};

TEST_P(Vfr, EachFrameKeepsItsOwnDuration) {
    const auto [codec, tolerance] = GetParam();
    const std::vector<double> secs{0.1, 0.25, 0.033, 0.033, 0.034, 0.4};
    EncoderSettings s = settingsFor(codec, 64, 48, 30.0);
    s.vfr = true;
    const fs::path path = test::scratchDir() / (std::string("vfr") + defaultExtension(codec));
    encode(path, s, secs);
    const auto times = frameTimes(path);
    ASSERT_EQ(times.size(), secs.size());
    double start = 0.0;
    for (std::size_t i = 0; i < secs.size(); ++i) {
        EXPECT_NEAR(times[i], start, tolerance) << "frame " << i;
        start += secs[i];
    }
    EXPECT_NEAR(probeVideo(path).duration, start, tolerance);
}

INSTANTIATE_TEST_SUITE_P(Export, Vfr,
                         ::testing::Values(std::pair{Codec::H264, 1e-4},
                                           std::pair{Codec::VP9, 1e-3},  // webm counts ms
                                           std::pair{Codec::ProRes, 1e-4},
                                           std::pair{Codec::Gif, 0.005},  // centiseconds
                                           std::pair{Codec::PngSequence, 1e-4}),
                         [](const auto& info) { return std::string(toString(info.param.first)); });

TEST(Encoder, OddSizesArePaddedWithTheEdgePixels) {
    const fs::path path = test::scratchDir() / "odd.mp4";
    encode(path, settingsFor(Codec::H264, 63, 47), {0.1, 0.1});
    const VideoInfo info = probeVideo(path);
    EXPECT_EQ(info.width, 64);
    EXPECT_EQ(info.height, 48);
    const auto frames = decodeFrames(path);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_GE(psnr(shadedFrame(63, 47, 0), frames[0]), 30.0);
    for (int y = 0; y < 47; ++y)  // the added column repeats its neighbour
        EXPECT_NEAR(frames[0].pixel(63, y)[1], frames[0].pixel(62, y)[1], 12) << y;
    const VideoInfo prores = probeVideo(
        encode(test::scratchDir() / "odd.mov", settingsFor(Codec::ProRes, 63, 47), {0.1}));
    EXPECT_EQ(prores.width, 64);  // 4:2:2 halves the width only
    EXPECT_EQ(prores.height, 47);
}

TEST(Encoder, ZeroFramesThrowAndLeaveNothing) {
    const fs::path dir = test::scratchDir();
    {
        VideoEncoder enc(dir / "none.mp4", settingsFor(Codec::H264));
        enc.add(shadedFrame(64, 48, 0), 0.001);  // shorter than half a frame: shown 0 times
        try {
            enc.finish();
            FAIL() << "expected InputError";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("no frames to encode"), std::string::npos);
        }
    }
    EXPECT_TRUE(folderEntries(dir).empty());
}

TEST(Encoder, AnUnfinishedEncoderRemovesItsTemporaryFile) {
    const fs::path dir = test::scratchDir();
    for (Codec codec : {Codec::H264, Codec::Gif, Codec::PngSequence}) {
        VideoEncoder enc(dir / (std::string("x") + defaultExtension(codec)), settingsFor(codec));
        enc.add(shadedFrame(64, 48, 0), 0.5);
        EXPECT_FALSE(folderEntries(dir).empty());
    }
    EXPECT_TRUE(folderEntries(dir).empty());
}

TEST(Encoder, AnUnwritableFolderIsAnInputErrorNamingIt) {
    const fs::path missing = test::scratchDir() / "no-such-folder" / "out.mp4";
    try {
        VideoEncoder enc(missing, settingsFor(Codec::H264));
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
    }
    EXPECT_THROW(VideoEncoder(missing.parent_path() / "seq", settingsFor(Codec::PngSequence)),
                 InputError);
    EXPECT_FALSE(fs::exists(missing.parent_path()));
}

TEST(Encoder, BadInputsAreInputErrors) {
    const fs::path dir = test::scratchDir();
    EXPECT_THROW(parseCodec("mpeg2", "--codec"), InputError);
    for (const char* name : {"h264", "h265", "vp9", "prores", "gif", "png"})
        EXPECT_STREQ(toString(parseCodec(name, "--codec")), name);
    EncoderSettings s = settingsFor(Codec::H264);
    s.fps = 0;
    EXPECT_THROW(VideoEncoder(dir / "a.mp4", s), InputError);
    s = settingsFor(Codec::H264);
    s.preset = "warp";
    EXPECT_THROW(VideoEncoder(dir / "a.mp4", s), InputError);
    s = settingsFor(Codec::VP9);
    s.crf = 64;
    EXPECT_THROW(VideoEncoder(dir / "a.webm", s), InputError);
    VideoEncoder enc(dir / "b.mp4", settingsFor(Codec::H264));
    EXPECT_THROW(enc.add(shadedFrame(32, 48, 0), 0.1), InputError);
    EXPECT_THROW(enc.add(shadedFrame(64, 48, 0), -1.0), InputError);
}

TEST(Encoder, APngSequenceReplacesOnlyAnEarlierSequence) {
    const fs::path dir = test::scratchDir();
    encode(dir / "seq", settingsFor(Codec::PngSequence), {0.1, 0.1, 0.1});
    encode(dir / "seq", settingsFor(Codec::PngSequence), {0.1});
    EXPECT_EQ(probeVideo(dir / "seq").frames, 1);
    EXPECT_EQ(folderEntries(dir).size(), 1u);
    fs::create_directory(dir / "photos");
    std::ofstream(dir / "photos" / "holiday.jpg") << "x";
    EXPECT_THROW(VideoEncoder(dir / "photos", settingsFor(Codec::PngSequence)), InputError);
    EXPECT_TRUE(fs::exists(dir / "photos" / "holiday.jpg"));
}

}  // namespace
}  // namespace tfs::video
