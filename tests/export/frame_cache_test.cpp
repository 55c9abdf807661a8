// The frame cache's key and its files.
#include "tfs/export/frame_cache.h"

#include <gtest/gtest.h>

#include "export_fixture.h"
#include "tfs/core/atomic_file.h"

namespace tfs::video {
namespace {

TEST(FrameKey, ChangesWithWhatDecidesThePixels) {
    const TransferFunction tf = fixture::band(300, 900, {1, 0, 0});
    RenderSettings r;
    r.width = r.height = 64;
    const std::string k = frameKey("vol", tf, Camera{}, r);
    EXPECT_EQ(k, frameKey("vol", tf, Camera{}, r));
    EXPECT_EQ(k.size(), 16u);
    EXPECT_NE(k, frameKey("other", tf, Camera{}, r));
    EXPECT_NE(k, frameKey("vol", fixture::band(300, 901, {1, 0, 0}), Camera{}, r));
    Camera turned;
    turned.azimuth = 1;
    EXPECT_NE(k, frameKey("vol", tf, turned, r));
    RenderSettings wide = r;
    wide.width = 65;
    EXPECT_NE(k, frameKey("vol", tf, Camera{}, wide));
    RenderSettings fine = r;
    fine.samplesPerVoxel = 3;
    EXPECT_NE(k, frameKey("vol", tf, Camera{}, fine));
    // Threads change the speed, not the pixels.
    RenderSettings threaded = r;
    threaded.threads = 3;
    EXPECT_EQ(k, frameKey("vol", tf, Camera{}, threaded));
}

TEST(FrameCache, StoresAndLoadsAndIgnoresBadEntries) {
    const auto dir = tfs::test::scratchDir() / "cache";
    const FrameCache cache(dir);
    EXPECT_FALSE(cache.load("0123456789abcdef", 4, 3));
    Image image(4, 3);
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        image.rgb[i] = static_cast<std::uint8_t>(i * 7);
    cache.store("0123456789abcdef", image);  // creates the folder
    const auto back = cache.load("0123456789abcdef", 4, 3);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->rgb, image.rgb);
    EXPECT_FALSE(cache.load("0123456789abcdef", 5, 3));  // another size: a miss
    writeFileAtomic(dir / "frame-ffffffffffffffff.png", "not a png");
    EXPECT_FALSE(cache.load("ffffffffffffffff", 4, 3));
}

TEST(FrameCache, DisabledCacheKeepsNothing) {
    const FrameCache cache;
    EXPECT_FALSE(cache.enabled());
    cache.store("0123456789abcdef", Image(2, 2));
    EXPECT_FALSE(cache.load("0123456789abcdef", 2, 2));
}

}  // namespace
}  // namespace tfs::video
