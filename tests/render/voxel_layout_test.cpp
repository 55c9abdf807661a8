// The compact voxel layout (16-bit gradient codes, for clinical-size volumes) against the exact
// one: the same values, the same gradient axis to a few codes, and images within a grey level on
// the sample CT, on the direct and the cached paths, for 1D and 2D TFs.
#include <gtest/gtest.h>

#include <filesystem>

#include "render_helpers.h"
#include "test_paths.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/histogram.h"
#include "tfs/render/ray_cache.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/lut.h"
#include "tfs/tf/tf_io.h"

namespace tfs {
namespace {

TEST(VoxelLayout, AutomaticIsExactForTheSampleAndCompactForAClinicalCt) {
    EXPECT_EQ(resolveLayout(VoxelLayout::automatic, 256.0 * 256 * 113), VoxelLayout::exact);
    EXPECT_EQ(resolveLayout(VoxelLayout::automatic, 512.0 * 512 * 460), VoxelLayout::compact);
    EXPECT_EQ(resolveLayout(VoxelLayout::exact, 512.0 * 512 * 460), VoxelLayout::exact);
    EXPECT_EQ(resolveLayout(VoxelLayout::compact, 8.0), VoxelLayout::compact);
    // The budget: a 512 x 512 x 460 CT within 2 GB (1.45 GB prepared, 2.41 exact).
    EXPECT_LT(512.0 * 512 * 460 * preparedBytesPerVoxel(VoxelLayout::compact), 1.5e9);
    EXPECT_GT(512.0 * 512 * 460 * preparedBytesPerVoxel(VoxelLayout::exact), 2.4e9);
}

class SampleCtLayouts : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        const auto ct = test::sourceDir() / "samples/data/ct-head.nhdr";
        ASSERT_TRUE(std::filesystem::exists(ct)) << ct << " missing (./tfs.sh samples makes it)";
        const Volume volume = loadVolume(ct);
        exact_ = new PreparedVolume(volume, VoxelLayout::exact);
        compact_ = new PreparedVolume(volume, VoxelLayout::compact);
    }
    static void TearDownTestSuite() {
        delete exact_;
        delete compact_;
    }
    static TransferFunction sampleTf(const char* name) {
        return loadTransferFunction(test::sourceDir() / "samples/tf" / name);
    }
    // Measured: mean 0.0007-0.0020, max 1 on the direct path; the cache's nearest gradient bin
    // can flip at a bin edge, one pixel 4 levels off (its own tolerance against the direct path
    // is 3).
    static void expectClose(const Image& a, const Image& b, const std::string& what,
                            int maxAbs = 1) {
        const auto d = compareImages(a, b);
        EXPECT_LT(d.meanAbs, 0.01) << what;
        EXPECT_LE(d.maxAbs, maxAbs) << what;
    }
    static inline PreparedVolume* exact_ = nullptr;
    static inline PreparedVolume* compact_ = nullptr;
};

TEST_F(SampleCtLayouts, SameValuesAndGradientAxis) {
    EXPECT_EQ(exact_->layout(), VoxelLayout::exact);
    EXPECT_EQ(compact_->layout(), VoxelLayout::compact);
    EXPECT_EQ(exact_->valueMin(), compact_->valueMin());
    EXPECT_EQ(exact_->valueMax(), compact_->valueMax());
    EXPECT_NEAR(exact_->gradientMax(), compact_->gradientMax(), 2e-3 * exact_->gradientMax());
    const auto a = valueGradientHistogram(*exact_, exact_->valueMin(), exact_->valueMax(),
                                          exact_->gradientMax(), 64, 16);
    const auto b = valueGradientHistogram(*compact_, exact_->valueMin(), exact_->valueMax(),
                                          exact_->gradientMax(), 64, 16);
    ASSERT_EQ(a.counts.size(), b.counts.size());
    std::size_t total = 0, moved = 0;
    for (std::size_t i = 0; i < a.counts.size(); ++i) {
        total += a.counts[i];
        moved += a.counts[i] > b.counts[i] ? a.counts[i] - b.counts[i] : 0;
    }
    // Only voxels on a bin edge change bins (the codes round by under a thousandth of a bin).
    EXPECT_LT(double(moved), 1e-3 * double(total));
}

TEST_F(SampleCtLayouts, DirectPathImagesWithinAGreyLevel) {
    RenderSettings s;
    s.width = s.height = 128;
    for (const char* name : {"ct-skin.json", "ct-bone.json", "ct-skull-skin.json"})
        for (const double azimuth : {0.0, 70.0}) {
            Camera c;
            c.azimuth = azimuth;
            c.elevation = -80;
            const TransferFunction tf = sampleTf(name);
            expectClose(render(*exact_, tf, c, s), render(*compact_, tf, c, s),
                        std::string(name) + " azimuth " + std::to_string(azimuth));
        }
}

TEST_F(SampleCtLayouts, TwoDimensionalTfAndCachedPathWithinAGreyLevel) {
    const TransferFunction2D tf =
        test::triangleTf(1200, 1600, 0.9 * exact_->gradientMax(), 300, 0.7, {1.0f, 0.95f, 0.85f});
    RenderSettings s;
    s.width = s.height = 96;
    Camera c;
    c.azimuth = 30;
    c.elevation = -60;
    const Image shown = render(*exact_, TransferFunction(tf), c, s);
    expectClose(shown, render(*compact_, TransferFunction(tf), c, s), "2D TF, direct");
    // Each cache on its volume's own grid (the gradient axes differ by a few codes).
    const LutDomain exactDomain = exact_->lutDomain(s, true);
    const LutDomain compactDomain = compact_->lutDomain(s, true);
    const RayCache exactCache(*exact_, c, s, exactDomain);
    const RayCache compactCache(*compact_, c, s, compactDomain);
    expectClose(exactCache.render(buildLut(TransferFunction(tf), exactDomain)),
                compactCache.render(buildLut(TransferFunction(tf), compactDomain)), "2D TF, cached",
                4);
    // Not a blank comparison.
    const auto blank = compareImages(shown, Image(s.width, s.height));
    EXPECT_GT(blank.meanAbs, 5.0);
}

}  // namespace
}  // namespace tfs
