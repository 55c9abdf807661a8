// A full disk, simulated by a writer that fails after N bytes: the error surfaces as tfs::Error
// and neither the final file nor the temporary one remains.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../../export/src/encoder_testing.h"
#include "test_frames.h"
#include "test_paths.h"
#include "tfs/core/error.h"

namespace tfs::video {
namespace {
namespace fs = std::filesystem;

EncoderSettings smallH264() {
    EncoderSettings s;
    s.codec = Codec::H264;
    s.width = 64;
    s.height = 48;
    s.threads = 1;
    return s;
}

void encodeTwentyFrames(VideoEncoder& enc) {
    for (int i = 0; i < 20; ++i) enc.add(test::shadedFrame(64, 48, i), 0.1);
    enc.finish();
}

// How far the file may grow, as a fraction of its full size: 0 fails in the header, 0.5 while
// frames are muxed, 0.97 in the trailer (the index, written last, then moved to the front).
class FailingWriter : public ::testing::TestWithParam<double> {};

TEST_P(FailingWriter, SurfacesAsErrorAndLeavesNoFile) {
    const fs::path dir = test::scratchDir();
    std::int64_t size = 0;
    {
        auto ok = EncoderTesting::withFailingWriter(dir / "ok.mp4", smallH264(), 1 << 30);
        encodeTwentyFrames(*ok);
        size = static_cast<std::int64_t>(fs::file_size(dir / "ok.mp4"));
        fs::remove(dir / "ok.mp4");
    }
    std::string message;
    try {
        const auto limit = static_cast<std::int64_t>(GetParam() * static_cast<double>(size));
        auto enc = EncoderTesting::withFailingWriter(dir / "full.mp4", smallH264(), limit);
        encodeTwentyFrames(*enc);
    } catch (const InputError& e) {
        FAIL() << "a full disk is not bad input: " << e.what();
    } catch (const Error& e) {
        message = e.what();
    }
    EXPECT_NE(message.find("No space left"), std::string::npos) << message;
    EXPECT_TRUE(fs::is_empty(dir)) << "a file was left behind";
}

INSTANTIATE_TEST_SUITE_P(Export, FailingWriter, ::testing::Values(0.0, 0.5, 0.97));

}  // namespace
}  // namespace tfs::video
