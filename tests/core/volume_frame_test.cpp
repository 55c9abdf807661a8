#include <gtest/gtest.h>

#include "tfs/core/volume.h"

namespace tfs {
namespace {

TEST(VolumeFrame, LeftHandedAxesAreMadeRightHandedByReversingSlices) {
    Volume v;
    v.dims = {2, 1, 3};
    v.spacing = {1, 1, 2};
    v.origin = {10, 20, 30};
    v.data = {0, 1, 10, 11, 20, 21};
    v.axes = {{{1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};  // left, anterior, superior
    v.orientationKnown = true;
    makeRightHanded(v);
    EXPECT_EQ(v.data, (std::vector<float>{20, 21, 10, 11, 0, 1}));
    EXPECT_EQ(v.axes[2], (std::array<double, 3>{0, 0, -1}));
    EXPECT_EQ(v.origin, (std::array<double, 3>{10, 20, 34}));  // the old last slice
    const Volume before = v;
    makeRightHanded(v);  // right-handed now: untouched
    EXPECT_EQ(v.data, before.data);
    EXPECT_EQ(v.origin, before.origin);
}

}  // namespace
}  // namespace tfs
