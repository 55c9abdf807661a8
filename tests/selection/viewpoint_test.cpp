// Viewpoint entropy on phantoms whose good and bad views are known.
#include "tfs/selection/viewpoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "phantoms.h"
#include "tfs/core/error.h"
#include "tfs/core/mask_ops.h"

namespace tfs {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::array<double, 3> toEye(const Camera& c) {
    const auto d = makeFrame(c, {0, 0, 0}, 1.0).direction;
    return {-d[0], -d[1], -d[2]};
}

double angleDeg(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return std::acos(std::clamp(dot, -1.0, 1.0)) / kDeg;
}

/// Opaque above 300: both of twoMaterial's spheres (500 and 1500) show.
TransferFunction1D showBoth() {
    TransferFunction1D tf;
    tf.color = {{0, {1, 1, 1}}, {2000, {1, 1, 1}}};
    tf.opacity = {{0, 0.0}, {250, 0.0}, {350, 0.8}, {2000, 0.8}};
    return tf;
}

struct Scene {
    PreparedVolume volume{test::twoMaterial(48)};
    RenderSettings settings;
    Lut lut;
    Scene() {
        settings.width = settings.height = 64;
        lut = buildLut(TransferFunction(showBoth()), volume.lutDomain(settings, false));
    }
    double scoreFrom(const std::array<double, 3>& eye, const std::vector<SelectedFeature>& f = {}) {
        // The one candidate's score, by asking for a single view along `eye`... via ranking all
        // candidates and picking the nearest one.
        ViewpointOptions o;
        o.settings = settings;
        o.candidates = 200;
        const auto r =
            f.empty() ? findBestViewpoint(volume, lut, o) : findBestViewpoint(volume, lut, f, o);
        double best = 1e9, score = 0;
        for (const auto& v : r.ranked) {
            const double a = angleDeg(toEye(v.camera), eye);
            if (a < best) best = a, score = v.score;
        }
        return score;
    }
};

TEST(Viewpoint, CameraFromDirectionMatchesTheRenderersFrame) {
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<std::array<double, 3>> dirs{{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1},
                                            {0, 1, 0}, {0, -1, 0}, {1, 1, 1}};
    for (int i = 0; i < 20; ++i) dirs.push_back({n(rng), n(rng), n(rng)});
    for (const auto& d : dirs) {
        const double len = std::hypot(d[0], d[1], d[2]);
        const auto eye = toEye(cameraFromDirection(d));
        for (int q = 0; q < 3; ++q) EXPECT_NEAR(eye[q], d[q] / len, 1e-9);
    }
    EXPECT_THROW(cameraFromDirection({0, 0, 0}), InputError);
}

TEST(Viewpoint, CandidatesCoverTheSphereEvenly) {
    const auto cams = sphereCandidates(64);
    ASSERT_EQ(cams.size(), 64u);
    std::array<double, 3> mean{0, 0, 0};
    double closest = 180, farthest = 0;  // over each candidate's nearest neighbour
    for (std::size_t i = 0; i < cams.size(); ++i) {
        const auto e = toEye(cams[i]);
        for (int q = 0; q < 3; ++q) mean[q] += e[q] / cams.size();
        double nearest = 180;
        for (std::size_t j = 0; j < cams.size(); ++j)
            if (j != i) nearest = std::min(nearest, angleDeg(e, toEye(cams[j])));
        closest = std::min(closest, nearest);
        farthest = std::max(farthest, nearest);
    }
    EXPECT_LT(std::hypot(mean[0], mean[1], mean[2]), 0.02);
    // 64 equal-area cells are about 25 degrees across.
    EXPECT_GT(closest, 15.0);
    EXPECT_LT(farthest, 35.0);
    EXPECT_THROW(sphereCandidates(0), InputError);
}

// Mean score of the views across the spheres' axis (x) minus that of the views along it.
double acrossMinusAlong(const ViewpointResult& r) {
    double across = 0, along = 0;
    int nAcross = 0, nAlong = 0;
    for (const auto& v : r.ranked) {
        const double a = angleDeg(toEye(v.camera), {1, 0, 0});
        if (a > 75 && a < 105) across += v.score, ++nAcross;
        if (a < 30 || a > 150) along += v.score, ++nAlong;
    }
    EXPECT_GT(nAcross, 0);
    EXPECT_GT(nAlong, 0);
    return across / std::max(nAcross, 1) - along / std::max(nAlong, 1);
}

TEST(Viewpoint, BestViewOfTwoSpheresIsAcrossTheirAxis) {
    Scene s;
    ViewpointOptions o;
    o.settings = s.settings;
    const auto r = findBestViewpoint(s.volume, s.lut, o);
    ASSERT_EQ(r.ranked.size(), 64u);
    for (std::size_t i = 1; i < r.ranked.size(); ++i)
        EXPECT_GE(r.ranked[i - 1].score, r.ranked[i].score);
    // Along x one sphere hides the other. The spheres (radius 9.6) are 22 voxels apart, so no
    // view more than 61 degrees off the axis has them overlap: the best view lies in that band
    // (5 degrees of slack for the coarse grid), and views across it score alike.
    const double offAxis = angleDeg(toEye(r.best().camera), {1, 0, 0});
    EXPECT_GT(offAxis, 56.0);
    EXPECT_LT(offAxis, 124.0);
    // And the worst views look along the axis (within 30 degrees).
    const double worst = angleDeg(toEye(r.ranked.back().camera), {1, 0, 0});
    EXPECT_TRUE(worst < 30.0 || worst > 150.0) << worst;
    EXPECT_GT(r.best().score, r.ranked.back().score + 0.05);
    EXPECT_GT(acrossMinusAlong(r), 0.02);
}

// A clip plane through the middle leaves one sphere: nothing hides anything any more, so views
// along the old axis score like views across it, where unclipped they score lower. The search
// once ignored clipping and still ranked the sphere the user had cut away.
TEST(Viewpoint, WhatClippingCutsAwayNeitherCountsNorHides) {
    Scene s;
    ViewpointOptions o;
    o.settings = s.settings;
    EXPECT_GT(acrossMinusAlong(findBestViewpoint(s.volume, s.lut, o)), 0.02);
    const Volume& v = s.volume.volume();
    const double middle = v.origin[0] + v.extent()[0] / 2;
    o.settings.clipping.planes.push_back(makePlane({-1, 0, 0}, -middle, "plane"));  // x <= middle
    EXPECT_NEAR(acrossMinusAlong(findBestViewpoint(s.volume, s.lut, o)), 0.0, 0.01);
    // Cutting away both spheres leaves nothing to rank; a box off the volume is refused.
    ViewpointOptions empty = o;
    empty.settings.clipping.planes.push_back(makePlane({1, 0, 0}, middle + 1, "plane"));
    EXPECT_THROW(findBestViewpoint(s.volume, s.lut, empty), InputError);
    ViewpointOptions outside = o;
    outside.settings.clipping.box = CropBox{{1000, 1001, 0, 1, 0, 1}};
    EXPECT_THROW(findBestViewpoint(s.volume, s.lut, outside), InputError);
}

TEST(Viewpoint, TwoDimensionalTfsRankAlike) {
    Scene s;
    TransferFunction2D tf;
    const double g = 2.0 * s.volume.gradientMax();  // every gradient magnitude
    tf.widgets = {{500, 400, g, 400, {1, 1, 1}, 0.8}, {1500, 400, g, 400, {1, 1, 1}, 0.8}};
    const Lut lut = buildLut(TransferFunction(tf), s.volume.lutDomain(s.settings, true));
    ViewpointOptions o;
    o.settings = s.settings;
    const auto r = findBestViewpoint(s.volume, lut, o);
    const double offAxis = angleDeg(toEye(r.best().camera), {1, 0, 0});
    EXPECT_GT(offAxis, 56.0);
    EXPECT_LT(offAxis, 124.0);
    // A LUT built for other settings (4096 value bins, these say 1024) is refused.
    ViewpointOptions coarser = o;
    coarser.settings.valueBins = 1024;
    EXPECT_THROW(findBestViewpoint(s.volume, s.lut, coarser), Error);
}

TEST(Viewpoint, AFeatureIsBestSeenFromItsOwnSide) {
    Scene s;
    // In the front view (+x to the right) sphere A (x = 0.27 n) fills the left half.
    SelectedFeature a{Camera{}, rectangleMask(64, 64, {0, 0, 32, 64})};
    const double fromA = s.scoreFrom({-1, 0, 0}, {a});
    const double fromB = s.scoreFrom({1, 0, 0}, {a});  // A hides behind B
    EXPECT_GT(fromA, fromB + 0.05);
    // The feature is A's half facing the front camera (+z): best seen from about there.
    ViewpointOptions o;
    o.settings = s.settings;
    const auto r = findBestViewpoint(s.volume, s.lut, {a}, o);
    EXPECT_LT(angleDeg(toEye(r.best().camera), {0, 0, 1}), 40.0);
    // A feature selected from the back is best seen from the back.
    SelectedFeature back{Camera{}, rectangleMask(64, 64, {32, 0, 32, 64})};
    back.camera.azimuth = 180;  // +x is now on the left: A is on the right
    const auto rb = findBestViewpoint(s.volume, s.lut, {back}, o);
    EXPECT_LT(angleDeg(toEye(rb.best().camera), {0, 0, -1}), 40.0);
}

TEST(Viewpoint, BadInputThrows) {
    Scene s;
    ViewpointOptions o;
    o.settings = s.settings;
    TransferFunction1D clear;
    clear.color = {{0, {1, 1, 1}}};
    clear.opacity = {{0, 0.0}, {2000, 0.0}};
    const Lut none = buildLut(TransferFunction(clear), s.lut.domain);
    EXPECT_THROW(findBestViewpoint(s.volume, none, o), InputError);
    ViewpointOptions bad = o;
    bad.candidates = 0;
    EXPECT_THROW(findBestViewpoint(s.volume, s.lut, bad), InputError);
    bad = o;
    bad.gridSize = 2;
    EXPECT_THROW(findBestViewpoint(s.volume, s.lut, bad), InputError);
    EXPECT_THROW(findBestViewpoint(s.volume, s.lut, std::vector<SelectedFeature>{}, o), InputError);
    EXPECT_THROW(findBestViewpoint(s.volume, s.lut, {{Camera{}, Mask(64, 64)}}, o), InputError);
    // The top-left corner shows only background: nothing visible to select.
    EXPECT_THROW(
        findBestViewpoint(s.volume, s.lut, {{Camera{}, rectangleMask(64, 64, {0, 0, 4, 4})}}, o),
        InputError);
}

TEST(Viewpoint, SheetShowsTheRankedViewsInAGrid) {
    Scene s;
    ViewpointOptions o;
    o.settings = s.settings;
    o.candidates = 8;
    const auto r = findBestViewpoint(s.volume, s.lut, o);
    const Image sheet = viewpointSheet(s.volume, s.lut, r, 5, 32, 3, s.settings);
    EXPECT_EQ(sheet.width, 3 * 32 + 2 * 4);
    EXPECT_EQ(sheet.height, 2 * 32 + 4);
    EXPECT_THROW(viewpointSheet(s.volume, s.lut, r, 0, 32, 3, s.settings), InputError);
}

// The studio once reported the camera's VTK angles (about the renderer's y axis) for the best
// view: on a head whose superior axis is voxel z, a view of the crown read "elevation 23". The
// angles reported must be the shown view's, in the patient frame, and the view upright.
TEST(Viewpoint, ReportedAnglesAreTheShownViewsInThePatientFrame) {
    Volume v = test::twoMaterial(48);
    v.orientationKnown = true;
    v.axes = {{{1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};  // left, anterior, superior (the sample CT)
    const PreparedVolume prepared(v);
    RenderSettings settings;
    settings.width = settings.height = 64;
    const Lut lut = buildLut(TransferFunction(showBoth()), prepared.lutDomain(settings, false));
    ViewpointOptions o;
    o.settings = settings;
    o.candidates = 32;
    const auto r = findBestViewpoint(prepared, lut, o);
    for (const ViewScore& s : r.ranked) {
        const CameraFrame f = makeFrame(s.camera, {0, 0, 0}, 1.0);
        // The eye and the image's up in LPS (voxel y is anterior: LPS y flips).
        const std::array<double, 3> eye{-f.direction[0], f.direction[1], -f.direction[2]};
        const std::array<double, 3> up{f.up[0], -f.up[1], f.up[2]};
        EXPECT_NEAR(std::sin(s.view.elevation * kDeg), eye[2], 1e-9);
        if (std::abs(eye[2]) < 0.999) {
            EXPECT_NEAR(std::atan2(eye[0], -eye[1]) / kDeg, s.view.azimuth, 1e-6);
            EXPECT_GT(up[2], 0.0);  // the head up
        }
    }
}

}  // namespace
}  // namespace tfs
