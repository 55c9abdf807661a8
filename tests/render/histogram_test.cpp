// The value x gradient-magnitude histogram uses the renderer's gradients: exact counts on a ramp.
#include "tfs/render/histogram.h"

#include <gtest/gtest.h>

#include <numeric>

namespace tfs {
namespace {

// Value 2 i with 2 mm spacing along x: the gradient is 1 per mm everywhere, borders included
// (one-sided differences there), and 0 along y and z.
Volume ramp() {
    Volume v;
    v.dims = {4, 3, 3};
    v.spacing = {2.0, 1.0, 1.0};
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i) v.data.push_back(2.0f * i);
    return v;
}

TEST(ValueGradientHistogram, CountsEveryVoxelInItsBin) {
    const PreparedVolume volume(ramp());
    const ValueGradientHistogram h = valueGradientHistogram(volume, 0, 6, 2.0, 3, 4);
    EXPECT_EQ(36u, std::accumulate(h.counts.begin(), h.counts.end(), std::size_t{0}));
    EXPECT_EQ(9u, h.at(0, 2));   // value 0, gradient 1 = half of 2
    EXPECT_EQ(9u, h.at(1, 2));   // value 2
    EXPECT_EQ(18u, h.at(2, 2));  // values 4 and 6: the top bin is closed
}

TEST(ValueGradientHistogram, LeavesOutWhatIsOffTheAxes) {
    const PreparedVolume volume(ramp());
    const auto steep = valueGradientHistogram(volume, 0, 6, 0.5, 3, 4);
    EXPECT_EQ(0u, std::accumulate(steep.counts.begin(), steep.counts.end(), std::size_t{0}));
    const auto narrow = valueGradientHistogram(volume, 1, 5, 2.0, 2, 2);
    EXPECT_EQ(18u, std::accumulate(narrow.counts.begin(), narrow.counts.end(), std::size_t{0}));
    EXPECT_TRUE(valueGradientHistogram(volume, 0, 6, 2.0, 0, 4).counts.empty());
}

}  // namespace
}  // namespace tfs
