#pragma once
// A three-keyframe linear animation of the two-material phantom, small enough that tweening and
// rendering it takes milliseconds.
#include <gtest/gtest.h>

#include <string>

#include "phantoms.h"
#include "test_paths.h"
#include "test_tfs.h"
#include "tfs/render/renderer.h"
#include "tfs/timeline/durations.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::video::fixture {

using test::band;

inline timeline::Keyframe key(const TransferFunction1D& tf, const std::string& label,
                              double hold = 0.0) {
    timeline::Keyframe k;
    k.tf = tf;
    k.label = label;
    k.hold = hold;
    return k;
}

class ExportTest : public ::testing::Test {
  protected:
    void SetUp() override { dir_ = tfs::test::scratchDir(); }

    /// Tween size 48, three keyframes, two linear segments of `frames` steps.
    timeline::Animation animation(int frames = 4) const {
        timeline::Animation an;
        an.width = an.height = 48;
        an.fps = 10;
        an.keyframes = {key(band(300, 900, {1.0f, 0.6f, 0.4f}), "Alpha", 0.2),
                        key(band(1100, 1700, {0.7f, 0.8f, 1.0f}), "Beta", 0.3),
                        key(band(300, 1700, {0.9f, 0.9f, 0.5f}), "Gamma")};
        an.segments = {{timeline::TweenMethod::Linear, frames, timeline::Easing::Linear},
                       {timeline::TweenMethod::Linear, frames, timeline::Easing::Linear}};
        return an;
    }

    timeline::Sequence tween(const timeline::Animation& an) const {
        return timeline::tweenAnimation(volume_, an, {});
    }

    PreparedVolume volume_{tfs::test::twoMaterial(32)};
    std::filesystem::path dir_;
};

}  // namespace tfs::video::fixture
