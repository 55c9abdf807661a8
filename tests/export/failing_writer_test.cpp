// A full disk, made real for the process: RLIMIT_FSIZE stops every file at N bytes (with
// SIGXFSZ ignored, write(2) then fails with EFBIG, as it fails with ENOSPC on a full disk). The
// error surfaces as an EnvironmentError naming the file, and neither the final file nor the
// temporary one remains.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "test_frames.h"
#include "test_paths.h"
#include "tfs/core/error.h"
#include "tfs/export/video_encoder.h"

namespace tfs::video {
namespace {
namespace fs = std::filesystem;

EncoderSettings settingsFor(Codec codec) {
    EncoderSettings s;
    s.codec = codec;
    s.width = 64;
    s.height = 48;
    s.threads = 1;
    return s;
}

void encodeTwentyFrames(const fs::path& path, Codec codec) {
    VideoEncoder enc(path, settingsFor(codec));
    for (int i = 0; i < 20; ++i) enc.add(test::shadedFrame(64, 48, i), 0.1);
    enc.finish();
}

/// Files this process writes stop at `bytes` while it lives.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        previousHandler_ = std::signal(SIGXFSZ, SIG_IGN);
        getrlimit(RLIMIT_FSIZE, &previous_);
        rlimit limit = previous_;
        limit.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &previous_);
        std::signal(SIGXFSZ, previousHandler_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

  private:
    rlimit previous_{};
    void (*previousHandler_)(int) = nullptr;
};

// How far the file may grow, as a fraction of its full size: 0 fails in the header, 0.5 while
// frames are muxed, 0.97 in the trailer (mp4: the index, written last, then moved to the front).
class FullDisk : public ::testing::TestWithParam<std::tuple<Codec, double>> {};

TEST_P(FullDisk, IsAnEnvironmentErrorNamingTheFileAndLeavesNoFile) {
    const auto [codec, fraction] = GetParam();
    const fs::path dir = test::scratchDir();
    const std::string name = codec == Codec::Gif ? "video.gif" : "video.mp4";
    encodeTwentyFrames(dir / name, codec);
    const auto size = fs::file_size(dir / name);
    fs::remove(dir / name);
    std::string message;
    try {
        const FileSizeLimit limit(static_cast<rlim_t>(fraction * static_cast<double>(size)));
        encodeTwentyFrames(dir / name, codec);
    } catch (const EnvironmentError& e) {
        message = e.what();
    } catch (const std::exception& e) {
        FAIL() << "not an EnvironmentError: " << e.what();
    }
    EXPECT_EQ(message.rfind((dir / name).string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_TRUE(fs::is_empty(dir)) << "a file was left behind";
}

INSTANTIATE_TEST_SUITE_P(Export, FullDisk,
                         ::testing::Combine(::testing::Values(Codec::H264, Codec::Gif),
                                            ::testing::Values(0.0, 0.5, 0.97)));

}  // namespace
}  // namespace tfs::video
