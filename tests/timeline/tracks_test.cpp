// Camera, clipping and caption tracks: turntables and orbits as one call, sampling at a time,
// key validation, and the tracks applied to a tweened sequence.
#include "tfs/timeline/tracks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "phantoms.h"
#include "test_tfs.h"
#include "tfs/core/error.h"
#include "tfs/core/vec3.h"
#include "tfs/timeline/durations.h"
#include "tfs/timeline/interpolate.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {
namespace {

using Vec = std::array<double, 3>;

// The two frames look the same way with the same up vector.
void expectSameView(const Camera& a, const Camera& b) {
    const CameraFrame fa = makeFrame(a, {0, 0, 0}, 1), fb = makeFrame(b, {0, 0, 0}, 1);
    for (int q = 0; q < 3; ++q) {
        EXPECT_NEAR(fa.direction[q], fb.direction[q], 1e-9) << "direction " << q;
        EXPECT_NEAR(fa.up[q], fb.up[q], 1e-9) << "up " << q;
    }
}

Camera azimuth(double degrees) {
    Camera c;
    c.azimuth = degrees;
    return c;
}

TEST(RotateCamera, AboutViewUpIsAzimuth) {
    expectSameView(azimuth(90), rotateCamera(Camera{}, {0, 1, 0}, 90));
    expectSameView(azimuth(-30), rotateCamera(Camera{}, {0, 2, 0}, -30));
}

TEST(RotateCamera, AboutXLooksFromBelowAndAboutTheViewAxisRolls) {
    // The eye at +z turned 90 degrees about +x goes to -y: looking up +y.
    const CameraFrame f = makeFrame(rotateCamera(Camera{}, {1, 0, 0}, 90), {0, 0, 0}, 1);
    EXPECT_NEAR(1.0, f.direction[1], 1e-9);
    // About the view axis: same direction, up turned by the angle.
    Camera c;
    c.azimuth = 40;
    c.elevation = 25;
    const CameraFrame f0 = makeFrame(c, {0, 0, 0}, 1);
    const Vec toEye{-f0.direction[0], -f0.direction[1], -f0.direction[2]};
    const CameraFrame f1 = makeFrame(rotateCamera(c, toEye, 35), {0, 0, 0}, 1);
    EXPECT_NEAR(1.0, dot(f0.direction, f1.direction), 1e-9);
    EXPECT_NEAR(std::cos(35 * M_PI / 180), dot(f0.up, f1.up), 1e-9);
}

TEST(RotateCamera, AFullTurnAboutAnyAxisComesBack) {
    Camera c;
    c.azimuth = 10;
    c.elevation = -50;
    c.roll = 20;
    c.zoom = 1.7;
    for (const Vec& axis : {Vec{0, 0, 1}, Vec{1, 1, 0}, Vec{0.3, -2, 0.5}}) {
        const Camera r = rotateCamera(c, axis, 360);
        expectSameView(c, r);
        EXPECT_DOUBLE_EQ(1.7, r.zoom);
        // Two half turns are one full turn.
        expectSameView(c, rotateCamera(rotateCamera(c, axis, 180), axis, 180));
    }
    EXPECT_THROW(rotateCamera(c, {0, 0, 0}, 10), InputError);
}

TEST(Turntable, OneCallSpinsEvenly) {
    const auto keys = turntable(Camera{}, {0, 1, 0}, 1.0, 5.0);
    ASSERT_EQ(2u, keys.size());
    expectSameView(Camera{}, cameraAt(keys, 0.5));  // before the first key
    expectSameView(azimuth(90), cameraAt(keys, 2.0));
    expectSameView(azimuth(180), cameraAt(keys, 3.0));
    expectSameView(azimuth(270), cameraAt(keys, 4.0));
    expectSameView(Camera{}, cameraAt(keys, 5.0));
    // About a tilted axis the eye stays on a cone around it: its angle to the axis is fixed.
    const Vec axis{0, 1, 1};
    const auto tilted = turntable(Camera{}, axis, 0.0, 1.0);
    for (double t : {0.0, 0.2, 0.45, 0.8}) {
        const CameraFrame f = makeFrame(cameraAt(tilted, t), {0, 0, 0}, 1);
        EXPECT_NEAR(-1 / std::sqrt(2.0),
                    dot(f.direction, {0, 1 / std::sqrt(2.0), 1 / std::sqrt(2.0)}), 1e-9);
    }
}

TEST(Orbit, OneCallInterpolatesBetweenTwoCameras) {
    Camera a, b;
    a.azimuth = 350;
    b.azimuth = 30;
    b.zoom = 4;
    const auto keys = orbit(a, b, 0.0, 2.0, Easing::Linear);
    const Camera mid = cameraAt(keys, 1.0);
    EXPECT_NEAR(10.0, std::fmod(mid.azimuth + 360.0, 360.0), 1e-9);  // the short way round
    EXPECT_NEAR(2.0, mid.zoom, 1e-9);                                // geometric
    EXPECT_THROW(orbit(a, b, 2.0, 2.0, Easing::Linear), InputError);
}

TEST(ClippingTrack, MidpointOfTwoKeysInterpolatesThePlanes) {
    ClippingKey k0, k1;
    k0.time = 1;
    k0.clipping.planes.push_back(makePlane({1, 0, 0}, 10, "k0"));
    k1.time = 3;
    k1.clipping.planes.push_back(makePlane({0, 1, 0}, 20, "k1"));
    k0.easing = Easing::Smoothstep;  // 0.5 stays 0.5
    const Clipping mid = clippingAt({k0, k1}, 2.0);
    ASSERT_EQ(1u, mid.planes.size());
    EXPECT_NEAR(1 / std::sqrt(2.0), mid.planes[0].normal[0], 1e-12);
    EXPECT_NEAR(1 / std::sqrt(2.0), mid.planes[0].normal[1], 1e-12);
    EXPECT_NEAR(15.0, mid.planes[0].d, 1e-12);
    // A quarter of the way with smoothstep: 3 u^2 - 2 u^3 = 0.15625.
    EXPECT_NEAR(10 + 10 * 0.15625, clippingAt({k0, k1}, 1.5).planes[0].d, 1e-12);
    EXPECT_NEAR(20.0, clippingAt({k0, k1}, 9.0).planes[0].d, 1e-12);
    EXPECT_FALSE(clippingAt({}, 1.0).active());
}

TEST(CaptionTrack, ShowsAndFades) {
    const std::vector<CaptionKey> keys{{1.0, 2.0, "skin"}, {4.0, 1.0, "bone"}};
    EXPECT_EQ("", captionAt(keys, 0.5).first);
    EXPECT_EQ("skin", captionAt(keys, 2.0).first);
    EXPECT_DOUBLE_EQ(1.0, captionAt(keys, 2.0).second);
    EXPECT_NEAR(0.5, captionAt(keys, 1.125).second, 1e-12);
    EXPECT_EQ("", captionAt(keys, 3.5).first);
    EXPECT_EQ("bone", captionAt(keys, 4.5).first);
}

TEST(TrackValidation, KeysOutsideTheAnimationOrAtOneTimeAreRefused) {
    Tracks t;
    t.camera = turntable(Camera{}, {0, 1, 0}, 0.0, 4.0);
    EXPECT_NO_THROW(validate(t, 4.0, "p.json"));
    EXPECT_THROW(validate(t, 3.0, "p.json"), InputError);
    t.camera[1].time = 0.0;
    try {
        validate(t, 4.0, "p.json");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("tracks.camera[1].time: two keys at one time"),
                  std::string::npos)
            << e.what();
    }
    Tracks c;
    c.clipping.resize(2);
    c.clipping[1].time = 1;
    c.clipping[1].clipping.box = CropBox{{0, 1, 0, 1, 0, 1}};  // a box appears: not interpolable
    EXPECT_THROW(validate(c, 2.0, "p.json"), InputError);
    Tracks n;
    n.captions.push_back({-1.0, 1.0, "x"});
    EXPECT_THROW(validate(n, 2.0, "p.json"), InputError);
}

class AppliedTracks : public ::testing::Test {
  protected:
    PreparedVolume volume{test::sphereRows(32)};
    Animation animation() const {
        Animation an;
        an.width = an.height = 48;
        an.fps = 10;
        Keyframe a, b;
        a.tf = test::band(300, 900, {1.0f, 0.6f, 0.4f});
        a.hold = 0.2;  // two frames of 0.1 s once the view moves
        b.tf = test::band(1100, 1700, {0.7f, 0.8f, 1.0f});
        an.keyframes = {a, b};
        an.segments = {{TweenMethod::Linear, 4, Easing::Linear}};
        return an;
    }
};

TEST_F(AppliedTracks, FramesFollowTheTurntableAndTheCut) {
    Animation an = animation();
    EXPECT_NEAR(0.7, animationEnd(an), 1e-12);  // hold 0.2 + 4 frames + the last's 0.1 s
    an.tracks.camera = turntable(Camera{}, {0, 0, 1}, 0.0, 0.6, 90);
    ClippingKey open, shut;
    open.clipping.planes.push_back(makePlane({1, 0, 0}, 0, "open"));
    shut.time = 0.6;
    shut.clipping.planes.push_back(makePlane({1, 0, 0}, 31, "shut"));
    an.tracks.clipping = {open, shut};
    validate(an, "test");
    SequenceOptions o;
    const Sequence seq = tweenAnimation(volume, an, o);
    // Keyframe, two hold frames, three in-betweens, keyframe: one frame every 0.1 s.
    ASSERT_EQ(7u, seq.frames.size());
    EXPECT_TRUE(seq.holdsExpanded);
    for (std::size_t j = 0; j < seq.frames.size(); ++j) {
        const Frame& f = seq.frames[j];
        SCOPED_TRACE(j);
        EXPECT_NEAR(0.1 * double(j), f.time, 1e-9);
        expectSameView(rotateCamera(Camera{}, {0, 0, 1}, 150.0 * f.time), f.camera);
        ASSERT_EQ(1u, f.clipping.planes.size());
        EXPECT_NEAR(31.0 * f.time / 0.6, f.clipping.planes[0].d, 1e-9);
        RenderSettings s = renderSettings(an);
        s.clipping = f.clipping;
        EXPECT_EQ(0, compareImages(render(volume, f.tf, f.camera, s), f.image).maxAbs);
    }
    const std::vector<double> d = frameDurations(an, seq);
    ASSERT_EQ(7u, d.size());
    for (double x : d) EXPECT_NEAR(0.1, x, 1e-12);
}

TEST_F(AppliedTracks, WithoutTracksFramesKeepTheirHoldsAndGetTimes) {
    const Animation an = animation();
    const Sequence seq = tweenAnimation(volume, an, SequenceOptions{});
    ASSERT_EQ(5u, seq.frames.size());
    EXPECT_FALSE(seq.holdsExpanded);
    EXPECT_NEAR(0.0, seq.frames[0].time, 1e-12);
    EXPECT_NEAR(0.3, seq.frames[1].time, 1e-12);  // after the hold
    EXPECT_NEAR(0.6, seq.frames[4].time, 1e-12);
    EXPECT_NEAR(0.3, frameDurations(an, seq)[0], 1e-12);
}

}  // namespace
}  // namespace tfs::timeline
