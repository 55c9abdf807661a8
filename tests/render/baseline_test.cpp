// Image regression against committed baselines (F3D style): a missing or differing baseline
// fails the test and leaves the new image in the test's scratch folder to inspect or adopt.
#include <gtest/gtest.h>

#include <filesystem>

#include "phantoms.h"
#include "render_helpers.h"
#include "test_paths.h"
#include "tfs/core/error.h"
#include "tfs/render/ray_cache.h"
#include "tfs/render/renderer.h"

namespace tfs {
namespace {

// Mean difference under 1 grey level, no pixel off by more than 24: room for compiler and libm
// differences, none for a changed shading, sampling or camera.
constexpr double kMeanTol = 1.0;
constexpr int kMaxTol = 24;

void expectMatchesBaseline(const Image& image, const std::string& name) {
    const auto baseline = test::sourceDir() / "tests" / "baselines" / (name + ".png");
    const auto fresh = test::scratchDir() / (name + ".png");
    writePng(fresh, image);
    if (!std::filesystem::exists(baseline)) {
        FAIL() << "no baseline " << baseline << "; the new image is " << fresh
               << " (copy it there once it looks right)";
    }
    const Image expected = readPng(baseline);
    ASSERT_EQ(expected.width, image.width);
    ASSERT_EQ(expected.height, image.height);
    const auto d = compareImages(expected, image);
    EXPECT_LT(d.meanAbs, kMeanTol) << "compare " << fresh << " with " << baseline;
    EXPECT_LE(d.maxAbs, kMaxTol) << "compare " << fresh << " with " << baseline;
}

TransferFunction1D skinAndCore() {
    TransferFunction1D tf;
    tf.color = {{200, {0.9f, 0.6f, 0.5f}},
                {700, {0.9f, 0.6f, 0.5f}},
                {1000, {1, 1, 0.9f}},
                {1600, {1, 1, 0.9f}}};
    tf.opacity = {{200, 0.0}, {400, 0.15}, {600, 0.15}, {800, 0.0}, {1100, 0.0}, {1400, 1.0}};
    return tf;
}

Camera oblique() {
    Camera c;
    c.azimuth = 35;
    c.elevation = 25;
    return c;
}

TEST(Baseline, ShadedShellAroundCoreDirectPath) {
    const PreparedVolume vol(test::nestedShellCore(64));
    RenderSettings s;
    s.width = s.height = 128;
    expectMatchesBaseline(render(vol, skinAndCore(), oblique(), s), "shell-core-direct");
}

TEST(Baseline, ShadedShellAroundCoreCachedPathMatchesTheSameBaseline) {
    const PreparedVolume vol(test::nestedShellCore(64));
    RenderSettings s;
    s.width = s.height = 128;
    const RayCache cache(vol, oblique(), s, vol.lutDomain(s, false));
    expectMatchesBaseline(cache.render(skinAndCore()), "shell-core-direct");
}

TEST(Baseline, AnisotropicPerspectiveSphere) {
    const PreparedVolume vol(test::sphere(48, 14.0, 1000, 0, {1.0, 1.0, 2.0}));
    RenderSettings s;
    s.width = 120;
    s.height = 90;
    s.background = {0.1f, 0.1f, 0.2f};
    Camera c;
    c.projection = Projection::Perspective;
    c.azimuth = 60;
    expectMatchesBaseline(render(vol, test::stepTf(400, 600, 0.8, {0.8f, 0.9f, 1.0f}), c, s),
                          "sphere-anisotropic-perspective");
}

}  // namespace
}  // namespace tfs
