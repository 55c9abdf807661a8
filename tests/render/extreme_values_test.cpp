// Volumes of extreme (finite) values crashed the renderer (issue 17): a constant volume of 1e8,
// alternating 0 and 1e20, or +-3e38. They must render (any image) or be refused with a reason.
#include <gtest/gtest.h>

#include "tfs/core/error.h"
#include "tfs/render/ray_cache.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/lut.h"

namespace tfs {
namespace {

Volume filled(const std::vector<float>& pattern) {
    Volume v;
    v.dims = {8, 8, 8};
    v.source = "extreme";
    for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data.push_back(pattern[i % pattern.size()]);
    return v;
}

TransferFunction1D everything() {
    TransferFunction1D tf;
    tf.color = {{-1e38, {1, 1, 1}}, {1e38, {1, 1, 1}}};
    tf.opacity = {{-1e38, 0.5}, {1e38, 0.5}};
    return tf;
}

TEST(ExtremeValues, ConstantAndHugeVolumesRenderOnBothPaths) {
    RenderSettings s;
    s.width = s.height = 32;
    for (const auto& pattern :
         std::vector<std::vector<float>>{{1e8f}, {-1e8f}, {0.0f, 1e20f}, {1.0f, 2.0f, -1e30f}}) {
        const PreparedVolume volume(filled(pattern));
        EXPECT_GT(volume.valueMax(), volume.valueMin());
        const Lut lut = buildLut(everything(), volume.lutDomain(s, false));
        const Image direct = render(volume, lut, Camera{}, s);
        EXPECT_EQ(direct.width, 32);
        const RayCache cache(volume, Camera{}, s, volume.lutDomain(s, false));
        EXPECT_EQ(cache.render(lut).width, 32);
        // 2D classification reads the gradient magnitude, which overflowed float before.
        const Image twoD =
            render(volume, buildLut(everything(), volume.lutDomain(s, true)), Camera{}, s);
        EXPECT_EQ(twoD.height, 32);
    }
}

TEST(ExtremeValues, ARangeWiderThanFloatCanClassifyIsRefused) {
    try {
        const PreparedVolume volume(filled({3e38f, -3e38f}));
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("too wide"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace tfs
