// Reading videos back: stream facts, frame times and decoded frames; bad files are InputErrors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "test_frames.h"
#include "test_paths.h"
#include "tfs/core/error.h"
#include "tfs/export/video_encoder.h"
#include "tfs/export/video_reader.h"

namespace tfs::video {
namespace {
namespace fs = std::filesystem;

fs::path encodeH264(const fs::path& path, int frames, double fps = 10.0) {
    EncoderSettings s;
    s.width = 64;
    s.height = 48;
    s.fps = fps;
    s.threads = 1;
    VideoEncoder enc(path, s);
    for (int i = 0; i < frames; ++i) enc.add(test::shadedFrame(64, 48, i), 1.0 / fps);
    enc.finish();
    return path;
}

void expectInputErrorNaming(const fs::path& path) {
    try {
        probeVideo(path);
        FAIL() << "expected InputError for " << path;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(decodeFrames(path), InputError);
}

TEST(Reader, MissingAndCorruptFilesAreInputErrors) {
    const fs::path dir = test::scratchDir();
    expectInputErrorNaming(dir / "missing.mp4");
    std::ofstream(dir / "empty.mp4").close();
    expectInputErrorNaming(dir / "empty.mp4");
    std::mt19937 rng(7);
    std::ofstream noise(dir / "noise.mp4", std::ios::binary);
    for (int i = 0; i < 20000; ++i) noise.put(static_cast<char>(rng() & 0xFF));
    noise.close();
    expectInputErrorNaming(dir / "noise.mp4");
    std::ofstream(dir / "text.gif") << "not a gif at all\n";
    expectInputErrorNaming(dir / "text.gif");
    fs::create_directory(dir / "no-frames");
    expectInputErrorNaming(dir / "no-frames");
}

TEST(Reader, FrameTimesOfAConstantRateVideoAreMultiplesOfThePeriod) {
    const fs::path path = encodeH264(test::scratchDir() / "cfr.mp4", 7, 25.0);
    const auto times = frameTimes(path);
    ASSERT_EQ(times.size(), 7u);
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(times[i], i / 25.0, 1e-6);
    const VideoInfo info = probeVideo(path);
    EXPECT_NEAR(info.duration, 7 / 25.0, 1e-6);
    EXPECT_NEAR(info.fps, 25.0, 1e-6);
}

TEST(Reader, DecodesAtMostMaxFramesInPresentationOrder) {
    const fs::path path = encodeH264(test::scratchDir() / "six.mp4", 6);
    const auto two = decodeFrames(path, 2);
    ASSERT_EQ(two.size(), 2u);
    const auto all = decodeFrames(path);
    ASSERT_EQ(all.size(), 6u);
    // The ball moves right: each frame is closest to its own input (B-frames reordered back).
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) {
            if (j == i) continue;
            EXPECT_GT(test::psnr(test::shadedFrame(64, 48, i), all[i]),
                      test::psnr(test::shadedFrame(64, 48, j), all[i]))
                << i << " vs " << j;
        }
    }
    EXPECT_EQ(compareImages(two[1], all[1]).maxAbs, 0);
}

TEST(Reader, TheContainerFollowsTheFinalExtensionNotTheTemporaryName) {
    const fs::path dir = test::scratchDir();
    EXPECT_EQ(probeVideo(encodeH264(dir / "a.mov", 2)).container, "mov");
    EXPECT_EQ(probeVideo(encodeH264(dir / "a.mkv", 2)).container, "matroska");
    // An extension that cannot hold H.264 falls back to mp4 (the codec's usual container).
    EXPECT_EQ(probeVideo(encodeH264(dir / "a.video", 2)).container, "mp4");
}

TEST(Reader, APngSequenceReportsItsDurations) {
    const fs::path dir = test::scratchDir() / "seq";
    EncoderSettings s;
    s.codec = Codec::PngSequence;
    s.width = 64;
    s.height = 48;
    s.fps = 20.0;
    {
        VideoEncoder enc(dir, s);
        enc.add(test::shadedFrame(64, 48, 0), 0.1);   // 2 files
        enc.add(test::shadedFrame(64, 48, 1), 0.05);  // 1 file
        enc.finish();
        EXPECT_EQ(enc.framesWritten(), 3);
    }
    EXPECT_TRUE(fs::exists(dir / "frame_00002.png"));
    EXPECT_TRUE(fs::exists(dir / "durations.json"));
    const VideoInfo info = probeVideo(dir);
    EXPECT_EQ(info.frames, 3);
    EXPECT_EQ(info.width, 64);
    EXPECT_NEAR(info.duration, 0.15, 1e-9);
    EXPECT_NEAR(info.fps, 20.0, 1e-9);
    const auto frames = decodeFrames(dir);
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(compareImages(frames[1], test::shadedFrame(64, 48, 0)).maxAbs, 0);
    EXPECT_EQ(compareImages(frames[2], test::shadedFrame(64, 48, 1)).maxAbs, 0);
}

}  // namespace
}  // namespace tfs::video
