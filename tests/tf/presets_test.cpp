#include "tfs/tf/presets.h"

#include <gtest/gtest.h>

#include "tfs/core/error.h"

namespace tfs {
namespace {

Volume ramp(float lo, float hi) {
    Volume v;
    v.dims = {101, 1, 1};
    for (int i = 0; i <= 100; ++i) v.data.push_back(lo + (hi - lo) * i / 100.0f);
    return v;
}

TEST(Presets, EveryPresetIsAValidTf) {
    const Volume mr = ramp(0, 255);
    ASSERT_GE(presetList().size(), 7u);
    for (const auto& p : presetList()) {
        const TransferFunction1D tf = makePreset(p.name, mr);
        EXPECT_NO_THROW(validate(tf, p.name)) << p.name;
        EXPECT_EQ(tf.name, p.name);
    }
}

TEST(Presets, CtPresetsAreInHounsfieldUnits) {
    const Volume any = ramp(0, 1);
    const auto bone = makePreset("ct-bone", any);
    EXPECT_GT(bone.opacityAt(1000), 0.8);   // cortical bone
    EXPECT_EQ(bone.opacityAt(40), 0.0);     // soft tissue
    EXPECT_EQ(bone.opacityAt(-1000), 0.0);  // air
    const auto skin = makePreset("ct-skin", any);
    EXPECT_EQ(skin.opacityAt(-1000), 0.0);
    EXPECT_GT(skin.opacityAt(0), 0.4);
    const auto lung = makePreset("ct-lung", any);
    EXPECT_GT(lung.opacityAt(-700), 0.0);
    EXPECT_EQ(lung.opacityAt(-1000), 0.0);  // air outside the body
    EXPECT_EQ(lung.opacityAt(40), 0.0);     // the body
    const auto vessels = makePreset("ct-vessels", any);
    EXPECT_GT(vessels.opacityAt(300), 5 * vessels.opacityAt(1200));
}

TEST(Presets, MrPresetsFollowTheVolumePercentiles) {
    const auto small = makePreset("mr-skin", ramp(0, 100));
    const auto large = makePreset("mr-skin", ramp(0, 1000));
    ASSERT_EQ(small.opacity.size(), large.opacity.size());
    for (std::size_t i = 0; i < small.opacity.size(); ++i) {
        EXPECT_NEAR(large.opacity[i].x, 10 * small.opacity[i].x, 1e-3) << i;
        EXPECT_EQ(large.opacity[i].alpha, small.opacity[i].alpha);
    }
    EXPECT_NEAR(small.opacity.front().x, 1 + 0.04 * 98, 0.5);  // between the 1st and 99th
}

TEST(Presets, DefaultByModalityOrHuRangeAndUnknownNamesRefused) {
    Volume ct = ramp(-1024, 2000);
    EXPECT_EQ(defaultPresetName(ct), "ct-bone");
    Volume mr = ramp(0, 255);
    EXPECT_EQ(defaultPresetName(mr), "mr-skin");
    mr.modality = "CT";
    EXPECT_EQ(defaultPresetName(mr), "ct-bone");
    ct.modality = "MR";
    EXPECT_EQ(defaultPresetName(ct), "mr-skin");
    EXPECT_THROW((void)makePreset("ct-brain", ct), InputError);
}

}  // namespace
}  // namespace tfs
