// The export pipeline on a tiny phantom animation: order, the frame cache across exports, what a
// changed keyframe re-renders, cancelling, and the rules for bad input.
#include "tfs/export/pipeline.h"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>

#include "export_fixture.h"
#include "tfs/core/error.h"
#include "tfs/export/video_reader.h"

namespace tfs::video {
namespace {

namespace fs = std::filesystem;

class Pipeline : public fixture::ExportTest {
  protected:
    /// Export at 64 px (the tween is 48 px, so every frame is rendered or read from the cache).
    ExportSettings settings(bool cache = true) const {
        ExportSettings s;
        s.encoder.codec = Codec::H264;
        s.encoder.width = s.encoder.height = 64;
        s.encoder.fps = 10;
        s.encoder.preset = "ultrafast";
        if (cache) s.cacheDir = dir_ / "cache";
        s.volumeKey = "twoMaterial(32)";
        s.pipeline.workers = 2;
        return s;
    }
    ExportStats exportOnce(const timeline::Animation& an, const fs::path& out,
                           const ExportSettings& s) const {
        const timeline::Sequence seq = tween(an);
        return exportVideo(volume_, an, seq, timeline::frameDurations(an, seq), out, s);
    }
};

TEST_F(Pipeline, FramesReachTheEncoderInSequenceOrderAtTheExportSize) {
    const timeline::Animation an = animation(4);
    const timeline::Sequence seq = tween(an);
    ExportSettings s = settings(false);
    s.pipeline.queueDepth = 2;
    std::vector<int> order;
    std::vector<Image> seen;
    s.pipeline.onFrame = [&](int j, const Image& image) {
        order.push_back(j);
        seen.push_back(image);
    };
    const auto stats =
        exportVideo(volume_, an, seq, timeline::frameDurations(an, seq), dir_ / "a.mp4", s);
    ASSERT_EQ(order.size(), seq.frames.size());
    RenderSettings r = timeline::renderSettings(an);
    r.width = r.height = 64;
    for (std::size_t j = 0; j < order.size(); ++j) {
        EXPECT_EQ(order[j], static_cast<int>(j));
        const Image direct = tfs::render(volume_, seq.frames[j].tf, seq.frames[j].camera, r);
        EXPECT_EQ(seen[j].rgb, direct.rgb) << "frame " << j;
    }
    EXPECT_EQ(stats.frames, 9);
    EXPECT_EQ(stats.rendered, 9);
    EXPECT_EQ(stats.reused, 0);
    EXPECT_TRUE(fs::is_regular_file(dir_ / "a.mp4"));
}

TEST_F(Pipeline, WrittenFramesAreTheRenderedFramesRepeatedForTheirDurations) {
    const timeline::Animation an = animation(3);
    const timeline::Sequence seq = tween(an);
    const std::vector<double> d = timeline::frameDurations(an, seq);
    ExportSettings s = settings(false);
    s.encoder.codec = Codec::PngSequence;  // lossless: pixels compare exactly
    const auto stats = exportVideo(volume_, an, seq, d, dir_ / "seq", s);
    const std::vector<Image> decoded = decodeFrames(dir_ / "seq");
    const std::vector<int> repeats = frameRepeats(d, an.fps);
    ASSERT_EQ(static_cast<int>(decoded.size()), stats.framesWritten);
    RenderSettings r = timeline::renderSettings(an);
    r.width = r.height = 64;
    std::size_t k = 0;
    for (std::size_t j = 0; j < seq.frames.size(); ++j) {
        const Image direct = tfs::render(volume_, seq.frames[j].tf, seq.frames[j].camera, r);
        for (int n = 0; n < repeats[j]; ++n, ++k) {
            ASSERT_LT(k, decoded.size());
            EXPECT_EQ(decoded[k].rgb, direct.rgb) << "frame " << j << " repeat " << n;
        }
    }
    EXPECT_EQ(k, decoded.size());
    EXPECT_GT(decoded.size(), seq.frames.size());  // the holds repeat the keyframes
}

TEST_F(Pipeline, SameSizeExportUsesTheTweenImages) {
    const timeline::Animation an = animation(3);
    ExportSettings s = settings(false);
    s.encoder.width = s.encoder.height = 0;  // the animation's 48 px
    const auto stats = exportOnce(an, dir_ / "same.mp4", s);
    EXPECT_EQ(stats.reused, stats.frames);
    EXPECT_EQ(stats.rendered, 0);
}

TEST_F(Pipeline, SecondExportReadsEveryFrameFromTheCache) {
    const timeline::Animation an = animation(4);
    const auto first = exportOnce(an, dir_ / "one.mp4", settings());
    EXPECT_EQ(first.rendered, 9);
    EXPECT_EQ(first.cacheHits, 0);
    const auto second = exportOnce(an, dir_ / "two.mp4", settings());
    EXPECT_EQ(second.rendered, 0);
    EXPECT_EQ(second.cacheHits, 9);
}

TEST_F(Pipeline, ChangingOneKeyframeRendersOnlyItsSegment) {
    timeline::Animation an = animation(4);
    (void)exportOnce(an, dir_ / "one.mp4", settings());
    // The last keyframe's TF changes: segment 1 (3 in-betweens and the keyframe) is new; keyframes
    // 0 and 1 and segment 0's in-betweens are as before.
    an.keyframes[2].tf = fixture::band(250, 1750, {0.2f, 0.9f, 0.5f});
    const auto second = exportOnce(an, dir_ / "two.mp4", settings());
    EXPECT_EQ(second.rendered, 4);
    EXPECT_EQ(second.cacheHits, 5);
}

TEST_F(Pipeline, CancelledExportLeavesNoFileAndKeepsItsCachedFrames) {
    const timeline::Animation an = animation(4);
    ExportSettings s = settings();
    s.pipeline.progress = [](const Progress& p) {
        EXPECT_EQ(p.total, 9);
        EXPECT_GE(p.etaSeconds, 0);
        return p.done < 3;
    };
    EXPECT_THROW(exportOnce(an, dir_ / "cut.mp4", s), Cancelled);
    EXPECT_FALSE(fs::exists(dir_ / "cut.mp4"));
    for (const auto& e : fs::directory_iterator(dir_))
        EXPECT_EQ(e.path().filename().string().find("cut"), std::string::npos) << e.path();
    // Resuming: what was rendered before the cancel comes from the cache.
    const auto resumed = exportOnce(an, dir_ / "cut.mp4", settings());
    EXPECT_GE(resumed.cacheHits, 3);
    EXPECT_EQ(resumed.cacheHits + resumed.rendered, 9);
    EXPECT_TRUE(fs::is_regular_file(dir_ / "cut.mp4"));
}

TEST_F(Pipeline, ZeroFramesIsAnInputErrorAndWritesNothing) {
    const FrameMaker make = [](int, int) { return Image(16, 16); };
    EncoderSettings e;
    e.width = e.height = 16;
    EXPECT_THROW(encodeFrames(0, make, {}, dir_ / "none.mp4", e, {}), InputError);
    EXPECT_FALSE(fs::exists(dir_ / "none.mp4"));
}

TEST_F(Pipeline, AWorkerErrorStopsTheExportWithoutAFile) {
    std::atomic<int> made{0};
    const FrameMaker make = [&](int j, int) {
        ++made;
        if (j == 5) throw InputError("frame 5", "broken");
        return Image(16, 16);
    };
    EncoderSettings e;
    e.width = e.height = 16;
    PipelineOptions o;
    o.workers = 2;
    o.queueDepth = 3;
    EXPECT_THROW(encodeFrames(40, make, std::vector<double>(40, 0.1), dir_ / "bad.mp4", e, o),
                 InputError);
    EXPECT_FALSE(fs::exists(dir_ / "bad.mp4"));
    EXPECT_LT(made.load(), 40);  // the queue bound: workers never ran far ahead
}

TEST_F(Pipeline, FisheyeDurationsSumToTheTotalInTheWrittenFile) {
    timeline::Animation an = animation(5);
    an.fisheye = timeline::Fisheye{1, 3.0};
    const timeline::Sequence seq = tween(an);
    const std::vector<double> d = timeline::frameDurations(an, seq);
    double total = 0;
    for (double x : d) total += x;
    ExportSettings s = settings(false);
    s.overlay.progressBar = true;
    const auto stats = exportVideo(volume_, an, seq, d, dir_ / "warp.mp4", s);
    const VideoInfo info = probeVideo(dir_ / "warp.mp4");
    EXPECT_NEAR(info.duration, total, 1.0 / an.fps);
    EXPECT_NEAR(info.frames, total * an.fps, 1.0);
    EXPECT_EQ(info.frames, stats.framesWritten);
    EXPECT_EQ(info.width, 64);
}

TEST_F(Pipeline, StaleTemporariesOfAKilledExportGo) {
    const auto touch = [](const fs::path& p) { std::ofstream(p) << "partial"; };
    touch(dir_ / ".clip.mp4.tmp-111");
    touch(dir_ / ".clip.mp4.tmp-222");
    touch(dir_ / ".other.mp4.tmp-333");
    fs::create_directory(dir_ / ".clip.mp4.tmp-444");  // a PNG sequence's folder
    const auto old = fs::file_time_type::clock::now() - std::chrono::hours(1);
    for (const char* n : {".clip.mp4.tmp-111", ".other.mp4.tmp-333", ".clip.mp4.tmp-444"})
        fs::last_write_time(dir_ / n, old);
    EXPECT_EQ(removeStaleTemporaries(dir_ / "clip.mp4", std::chrono::minutes(10)), 2);
    EXPECT_FALSE(fs::exists(dir_ / ".clip.mp4.tmp-111"));
    EXPECT_FALSE(fs::exists(dir_ / ".clip.mp4.tmp-444"));
    EXPECT_TRUE(fs::exists(dir_ / ".clip.mp4.tmp-222"));   // recent: maybe a live export
    EXPECT_TRUE(fs::exists(dir_ / ".other.mp4.tmp-333"));  // another output's
}

/// Pixels of the bar's middle row that are lit (the filled part is light orange).
int barLength(const Image& image) {
    const Band bar = progressBand(image.width, image.height);
    int lit = 0;
    for (int x = 0; x < image.width; ++x)
        lit += image.pixel(x, (bar.top + bar.bottom) / 2)[0] > 150;
    return lit;
}

TEST_F(Pipeline, ProgressBarMovesDuringAHeldFrame) {
    const FrameMaker make = [](int, int) { return Image(96, 96); };
    EncoderSettings e;
    e.width = e.height = 96;
    e.fps = 10;
    e.preset = "ultrafast";
    PipelineOptions o;
    o.progressBar = true;
    const int written = encodeFrames(2, make, {1.0, 0.5}, dir_ / "bar.mp4", e, o);
    EXPECT_EQ(written, 15);
    const std::vector<Image> frames = decodeFrames(dir_ / "bar.mp4");
    ASSERT_EQ(frames.size(), 15u);
    // One source frame held for 10 periods, yet the bar grows from period to period.
    for (std::size_t k = 1; k < frames.size(); ++k)
        EXPECT_GT(barLength(frames[k]), barLength(frames[k - 1])) << "period " << k;
    EXPECT_NEAR(barLength(frames.front()), 96 * 0.5 / 15, 2);
    EXPECT_NEAR(barLength(frames.back()), 96 * 14.5 / 15, 2);
}

}  // namespace
}  // namespace tfs::video
