// The shared 3-vector helpers against answers worked out by hand.
#include "tfs/core/vec3.h"

#include <gtest/gtest.h>

namespace tfs {
namespace {

void expectNear(const Vec3& expected, const Vec3& measured, double tol = 1e-12) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(expected[i], measured[i], tol) << "component " << i;
}

TEST(Vec3, RotationIsRightHandedAboutTheAxis) {
    expectNear({0, 1, 0}, rotate({1, 0, 0}, {0, 0, 1}, 90));  // x -> y about +z
    expectNear({0, 0, 1}, rotate({0, 1, 0}, {1, 0, 0}, 90));  // y -> z about +x
    expectNear({-1, 0, 0}, rotate({1, 0, 0}, {0, 1, 0}, 180));
    // About the diagonal a third of a turn cycles the axes: x -> y -> z.
    const double r = 1 / std::sqrt(3.0);
    expectNear({0, 1, 0}, rotate({1, 0, 0}, {r, r, r}, 120));
    // The component along the axis stays; the length stays.
    const Vec3 v{0.3, -2, 5}, turned = rotate(v, normalised({1, 2, 2}), 37);
    EXPECT_NEAR(length(v), length(turned), 1e-12);
    EXPECT_NEAR(dot(v, {1, 2, 2}), dot(turned, {1, 2, 2}), 1e-12);
}

TEST(Vec3, CrossDotAndNormalisation) {
    expectNear({0, 0, 1}, cross({1, 0, 0}, {0, 1, 0}));
    expectNear({0, 0, -1}, cross({0, 1, 0}, {1, 0, 0}));
    EXPECT_EQ(dot({1, 2, 3}, {4, -5, 6}), 12.0);
    expectNear({0.6, 0, 0.8}, normalised({3, 0, 4}));
    expectNear({0, 0, 0}, normalised({0, 0, 0}));  // no direction: unchanged, no NaN
    expectNear({1, 1, 1}, minus({2, 3, 4}, {1, 2, 3}));
}

}  // namespace
}  // namespace tfs
