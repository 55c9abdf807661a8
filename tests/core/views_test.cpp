#include "tfs/core/views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tfs/core/error.h"

namespace tfs {
namespace {

using Vec = std::array<double, 3>;

void expectNear(const Vec& a, const Vec& b, const char* what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-9) << what << " component " << c;
}

struct Expected {
    NamedView view;
    Vec direction, up;  // in LPS
};

// Anterior: the eye in front of the face looking posterior, head up; superior: looking down
// at the crown with the face up; and so on.
const Expected kViews[] = {
    {NamedView::Anterior, {0, 1, 0}, {0, 0, 1}},   {NamedView::Posterior, {0, -1, 0}, {0, 0, 1}},
    {NamedView::Left, {-1, 0, 0}, {0, 0, 1}},      {NamedView::Right, {1, 0, 0}, {0, 0, 1}},
    {NamedView::Superior, {0, 0, -1}, {0, -1, 0}}, {NamedView::Inferior, {0, 0, 1}, {0, -1, 0}},
};

TEST(Views, IdentityFrameLooksAlongThePatientAxesWithTheHeadUp) {
    Volume v;
    v.orientationKnown = true;
    for (const auto& e : kViews) {
        const CameraFrame f = makeFrame(viewCamera(v, e.view), {0, 0, 0}, 1.0);
        expectNear(f.direction, e.direction, toString(e.view));
        expectNear(f.up, e.up, toString(e.view));
    }
    // Facing the patient, the patient's left is on the image's right.
    const CameraFrame front = makeFrame(viewCamera(v, NamedView::Anterior), {0, 0, 0}, 1.0);
    expectNear(front.right, {1, 0, 0}, "anterior right");
}

TEST(Views, RotatedFrameTakesTheViewIntoVoxelAxes) {
    // A NIfTI RAS volume: voxel axes point right, anterior, superior.
    Volume v;
    v.orientationKnown = true;
    v.axes = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    // An oblique one: axes turned 30 degrees about superior.
    Volume o;
    o.orientationKnown = true;
    const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
    o.axes = {{{c, s, 0}, {-s, c, 0}, {0, 0, 1}}};
    for (const Volume* vol : {&v, &o})
        for (const auto& e : kViews) {
            const CameraFrame f = makeFrame(viewCamera(*vol, e.view), {0, 0, 0}, 1.0);
            // Back to LPS: sum over voxel axes of the frame's components.
            Vec dir{0, 0, 0}, up{0, 0, 0};
            for (int a = 0; a < 3; ++a)
                for (int k = 0; k < 3; ++k) {
                    dir[k] += f.direction[a] * vol->axes[a][k];
                    up[k] += f.up[a] * vol->axes[a][k];
                }
            expectNear(dir, e.direction, toString(e.view));
            expectNear(up, e.up, toString(e.view));
        }
}

TEST(Views, CameraFromDirectionsRoundTrips) {
    std::mt19937 rng(7);
    std::normal_distribution<double> n;
    for (int t = 0; t < 200; ++t) {
        Vec eye{n(rng), n(rng), n(rng)}, up{n(rng), n(rng), n(rng)};
        const CameraFrame f = makeFrame(cameraFromDirections(eye, up), {0, 0, 0}, 1.0);
        const double le = std::sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.direction[c], -eye[c] / le, 1e-9);
        // The up vector is the wanted one made orthogonal to the view direction.
        const double along =
            up[0] * f.direction[0] + up[1] * f.direction[1] + up[2] * f.direction[2];
        Vec o{up[0] - along * f.direction[0], up[1] - along * f.direction[1],
              up[2] - along * f.direction[2]};
        const double lo = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.up[c], o[c] / lo, 1e-8);
    }
}

TEST(Views, NamesParseAndUnknownOnesAreRefused) {
    EXPECT_EQ(parseNamedView("Anterior"), NamedView::Anterior);
    EXPECT_EQ(parseNamedView("S"), NamedView::Superior);
    EXPECT_EQ(parseNamedView("left"), NamedView::Left);
    EXPECT_THROW((void)parseNamedView("front"), InputError);
    Volume unknown;
    unknown.source = "v.nrrd";
    EXPECT_NE(viewFrameNotice(unknown).find("v.nrrd: no patient orientation"), std::string::npos);
    unknown.orientationKnown = true;
    EXPECT_TRUE(viewFrameNotice(unknown).empty());
}

TEST(Views, KeepsZoomAndProjectionOfTheBase) {
    Camera base;
    base.zoom = 2.5;
    base.projection = Projection::Perspective;
    base.viewAngle = 20;
    const Camera c = viewCamera(Volume{}, NamedView::Left, base);
    EXPECT_EQ(c.zoom, 2.5);
    EXPECT_EQ(c.projection, Projection::Perspective);
    EXPECT_EQ(c.viewAngle, 20);
}

TEST(Views, PatientAnglesNameTheSideTheViewIsFrom) {
    // A NIfTI RAS volume, so the angles cannot come from the voxel axes by accident.
    Volume v;
    v.orientationKnown = true;
    v.axes = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    const struct {
        NamedView view;
        double azimuth, elevation;
    } expected[] = {{NamedView::Anterior, 0, 0},  {NamedView::Left, 90, 0},
                    {NamedView::Right, -90, 0},   {NamedView::Posterior, 180, 0},
                    {NamedView::Superior, 0, 90}, {NamedView::Inferior, 0, -90}};
    for (const auto& e : expected) {
        const PatientAngles a = patientAngles(v, viewCamera(v, e.view));
        EXPECT_NEAR(std::abs(std::remainder(a.azimuth - e.azimuth, 360.0)), 0.0, 1e-6)
            << toString(e.view);
        EXPECT_NEAR(a.elevation, e.elevation, 1e-6) << toString(e.view);
    }
}

TEST(Views, UprightCamerasHaveTheHeadUp) {
    Volume v;
    v.orientationKnown = true;
    v.axes = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int i = 0; i < 50; ++i) {
        const Vec eye{n(rng), n(rng), n(rng)};
        const CameraFrame f = makeFrame(uprightCamera(v, eye), {0, 0, 0}, 1.0);
        const double len = std::sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(-f.direction[c], eye[c] / len, 1e-9);
        EXPECT_NEAR(f.right[2], 0.0, 1e-9);  // superior is voxel z here: level horizon
        EXPECT_GT(f.up[2], 0.0);
    }
    // Straight down the superior axis: the face (anterior, voxel -y here) up, as the S view.
    const CameraFrame top = makeFrame(uprightCamera(v, {0, 0, 1}), {0, 0, 0}, 1.0);
    expectNear(top.up, {0, 1, 0}, "superior view up");
}

}  // namespace
}  // namespace tfs
