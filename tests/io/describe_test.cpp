#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "phantoms.h"
#include "tfs/core/error.h"
#include "tfs/io/volume_io.h"

namespace tfs {
namespace {

// The values 1..100 in a shuffled order: every statistic has a closed form.
Volume oneToHundred() {
    Volume v;
    v.dims = {10, 5, 2};
    v.spacing = {0.5, 1.0, 2.0};
    v.origin = {1, 2, 3};
    v.sourceType = ScalarType::Int16;
    v.source = "hundred.nrrd";
    v.data.resize(100);
    std::iota(v.data.begin(), v.data.end(), 1.0f);
    std::mt19937 rng(42);
    std::shuffle(v.data.begin(), v.data.end(), rng);
    return v;
}

TEST(Describe, ClosedFormStatisticsOfOneToHundred) {
    const VolumeInfo info = describe(oneToHundred(), 10);
    EXPECT_EQ(info.dims, (std::array<int, 3>{10, 5, 2}));
    EXPECT_EQ(info.spacing, (std::array<double, 3>{0.5, 1.0, 2.0}));
    EXPECT_EQ(info.origin, (std::array<double, 3>{1, 2, 3}));
    EXPECT_EQ(info.sourceType, ScalarType::Int16);
    EXPECT_FLOAT_EQ(info.minValue, 1.0f);
    EXPECT_FLOAT_EQ(info.maxValue, 100.0f);
    EXPECT_NEAR(info.mean, 50.5, 1e-9);
    EXPECT_NEAR(info.stddev, std::sqrt((100.0 * 100.0 - 1.0) / 12.0), 1e-9);  // population
    // Linear interpolation between order statistics: rank p/100 * (n - 1).
    const float expected[5] = {1.99f, 25.75f, 50.5f, 75.25f, 99.01f};
    for (int p = 0; p < 5; ++p) EXPECT_NEAR(info.percentiles[p], expected[p], 1e-4) << p;
    ASSERT_EQ(info.histogram.size(), 10u);
    for (std::size_t b = 0; b < 10; ++b) EXPECT_EQ(info.histogram[b], 10u) << b;
}

TEST(Describe, ConstantVolumeAndPhantom) {
    Volume flat;
    flat.dims = {4, 4, 4};
    flat.data.assign(64, -7.0f);
    const VolumeInfo f = describe(flat, 8);
    EXPECT_EQ(f.histogram[0], 64u);
    EXPECT_EQ(std::accumulate(f.histogram.begin(), f.histogram.end(), std::size_t{0}), 64u);
    EXPECT_DOUBLE_EQ(f.stddev, 0.0);
    for (float p : f.percentiles) EXPECT_FLOAT_EQ(p, -7.0f);

    // A sphere of 1000 in 0: the two extreme bins hold everything but the 1-voxel edge.
    const Volume s = test::sphere(32, 10.0);
    const VolumeInfo info = describe(s, 64);
    const std::size_t total =
        std::accumulate(info.histogram.begin(), info.histogram.end(), std::size_t{0});
    EXPECT_EQ(total, s.voxelCount());
    EXPECT_FLOAT_EQ(info.minValue, 0.0f);
    EXPECT_FLOAT_EQ(info.maxValue, 1000.0f);
    EXPECT_GT(info.histogram.front() + info.histogram.back(), total * 9 / 10);
    EXPECT_FLOAT_EQ(info.percentiles[0], 0.0f);
    EXPECT_FLOAT_EQ(info.percentiles[4], 1000.0f);  // the sphere fills ~13% of the cube
}

TEST(DescribeErrors, EmptyNonFiniteAndNoBins) {
    Volume empty;
    empty.source = "empty.nrrd";
    EXPECT_THROW(describe(empty), InputError);
    Volume v = oneToHundred();
    EXPECT_THROW(describe(v, 0), InputError);
    v.data[5] = std::nanf("");
    try {
        describe(v);
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("hundred.nrrd"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace tfs
