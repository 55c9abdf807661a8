// Orientation letters and scale bar against what the renderer actually shows: a blob on the
// patient's right must appear at the edge the letter R names, and the bar's length must match the
// pixel size measured on a box of known width.
#include "tfs/render/annotations.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render_helpers.h"
#include "tfs/core/error.h"
#include "tfs/core/views.h"
#include "tfs/render/renderer.h"

namespace tfs {
namespace {

using test::measure;

RenderSettings unshaded(int w, int h) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.shading.enabled = false;
    return s;
}

// A small ball of 1000 at voxel (cx, cy, cz) in an n^3 volume of 0.
Volume ball(int n, int cx, int cy, int cz, double r) {
    Volume v;
    v.dims = {n, n, n};
    v.data.assign(v.voxelCount(), 0.0f);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const double d =
                    std::sqrt((i - cx) * (i - cx) + (j - cy) * (j - cy) + (k - cz) * (k - cz));
                v.data[v.index(i, j, k)] =
                    static_cast<float>(std::clamp(r + 0.5 - d, 0.0, 1.0)) * 1000.0f;
            }
    v.orientationKnown = true;
    return v;
}

TEST(Annotations, AnteriorViewShowsThePatientsRightOnTheImagesLeft) {
    // LPS voxel axes: low x is the patient's right. A RAS volume (axes right, anterior,
    // superior): high x is the patient's right. Either way the ball on the right must show on
    // the image's left, where the letter R is.
    Volume lps = ball(32, 6, 16, 16, 4);
    Volume ras = ball(32, 25, 16, 16, 4);
    ras.axes = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    const auto tf = test::stepTf(400, 600, 1.0, {1, 1, 1});
    for (Volume* v : {&lps, &ras}) {
        const Camera anterior = viewCamera(*v, NamedView::Anterior);
        const EdgeLabels l = edgeLabels(*v, anterior);
        EXPECT_EQ(l.left, "R");
        EXPECT_EQ(l.right, "L");
        EXPECT_EQ(l.top, "S");
        EXPECT_EQ(l.bottom, "I");
        EXPECT_TRUE(l.patientFrame);
        const Image img = render(PreparedVolume(*v), tf, anterior, unshaded(64, 64));
        const auto blob = measure(img);
        ASSERT_GT(blob.area, 10);
        EXPECT_LT(blob.cx, 24.0) << "the patient's right is not on the image's left";
    }
}

TEST(Annotations, OtherViewsAndObliqueOnes) {
    Volume v = ball(16, 8, 8, 8, 2);
    const EdgeLabels superior = edgeLabels(v, viewCamera(v, NamedView::Superior));
    // From above with the face up: the patient's right is on the viewer's right.
    EXPECT_EQ(superior.top, "A");
    EXPECT_EQ(superior.right, "R");
    const EdgeLabels inferior = edgeLabels(v, viewCamera(v, NamedView::Inferior));
    EXPECT_EQ(inferior.top, "A");
    EXPECT_EQ(inferior.left, "R");  // the radiological axial view, from the feet
    const EdgeLabels left = edgeLabels(v, viewCamera(v, NamedView::Left));
    EXPECT_EQ(left.left, "A");
    EXPECT_EQ(left.right, "P");
    // Turned 30 degrees from anterior towards the patient's right: the image's right edge
    // points mostly left, somewhat anterior.
    const double s = std::sin(std::numbers::pi / 6), c = std::cos(std::numbers::pi / 6);
    const Camera oblique = cameraFromDirections({-s, -c, 0}, {0, 0, 1});
    const EdgeLabels o = edgeLabels(v, oblique);
    EXPECT_EQ(o.right, "LA");
    EXPECT_EQ(o.left, "RP");
    EXPECT_EQ(o.top, "S");
}

TEST(Annotations, WithoutAPatientFrameTheLettersNameVolumeAxesAndSaySo) {
    Volume v = ball(16, 8, 8, 8, 2);
    v.orientationKnown = false;
    v.source = "phantom.nrrd";
    const EdgeLabels l = edgeLabels(v, Camera{});  // looks down -Z with +Y up
    EXPECT_FALSE(l.patientFrame);
    EXPECT_EQ(l.right, "+X");
    EXPECT_EQ(l.top, "+Y");
    EXPECT_EQ(l.left, "-X");
    Annotations a;
    a.orientationMarker = true;
    const auto notices = annotationNotices(v, {Camera{}, Camera{}}, a);
    ASSERT_EQ(notices.size(), 1u);
    EXPECT_NE(notices[0].find("phantom.nrrd has no patient frame"), std::string::npos);
    v.orientationKnown = true;
    EXPECT_TRUE(annotationNotices(v, {Camera{}}, a).empty());
}

// A box 60 mm wide (x) in a volume of 1.5 mm voxels; the surface at value 500 lies at exactly
// +-30 mm from the centre.
Volume box() {
    Volume v;
    v.dims = {72, 40, 40};
    v.spacing = {1.5, 1.5, 1.5};
    v.data.assign(v.voxelCount(), 0.0f);
    const double cx = 0.5 * (v.dims[0] - 1) * 1.5;
    for (int k = 0; k < v.dims[2]; ++k)
        for (int j = 0; j < v.dims[1]; ++j)
            for (int i = 0; i < v.dims[0]; ++i) {
                const double inside = 30.0 - std::abs(i * 1.5 - cx);  // mm inside the face
                v.data[v.index(i, j, k)] =
                    static_cast<float>(std::clamp(0.5 + inside / 1.5, 0.0, 1.0)) * 1000.0f;
            }
    return v;
}

TEST(Annotations, ScaleBarLengthMatchesTheMeasuredPixelSize) {
    const Volume v = box();
    const PreparedVolume prepared(v);
    const auto tf = test::stepTf(499, 501, 1.0, {1, 1, 1});
    for (double zoom : {1.0, 1.7}) {
        Camera cam;  // looks down -Z: x runs along the image's width
        cam.zoom = zoom;
        const Image img = render(prepared, tf, cam, unshaded(300, 200));
        const auto blob = measure(img);
        const double measured = 60.0 / (blob.maxX - blob.minX + 1);  // mm per pixel
        EXPECT_NEAR(millimetresPerPixel(v, cam, 200), measured, 0.02 * measured);
        const auto bar = scaleBar(v, cam, 300, 200);
        ASSERT_TRUE(bar);
        EXPECT_NEAR(bar->pixels, bar->millimetres / measured, 1.0) << "zoom " << zoom;
        // A round length, at most a quarter of the width.
        const double mant =
            bar->millimetres / std::pow(10, std::floor(std::log10(bar->millimetres)));
        EXPECT_TRUE(std::abs(mant - 1) < 1e-9 || std::abs(mant - 2) < 1e-9 ||
                    std::abs(mant - 5) < 1e-9)
            << bar->millimetres;
        EXPECT_LE(bar->pixels, 75.0 + 1e-9);
        EXPECT_GT(bar->pixels, 75.0 / 2.5);

        // The drawn bar: the longest white run on any row of the bottom-right quarter.
        Image canvas(300, 200);
        Annotations a;
        a.scaleBar = true;
        drawAnnotations(canvas, v, cam, a, text::Font(annotationFontHeight(300, 200)));
        int longest = 0;
        for (int y = 100; y < 200; ++y)
            for (int x = 150, run = 0; x < 300; ++x) {
                run = canvas.pixel(x, y)[0] == 255 ? run + 1 : 0;
                longest = std::max(longest, run);
            }
        EXPECT_NEAR(longest, bar->millimetres / measured, 1.0) << "zoom " << zoom;
    }
}

TEST(Annotations, PerspectiveViewsHaveNoScaleBarAndOneNotice) {
    const Volume v = box();
    Camera p;
    p.projection = Projection::Perspective;
    EXPECT_FALSE(scaleBar(v, p, 100, 100));
    EXPECT_THROW((void)millimetresPerPixel(v, p, 100), InputError);
    Annotations a;
    a.scaleBar = true;
    const auto notices = annotationNotices(v, {p, p, p}, a);
    ASSERT_EQ(notices.size(), 1u);
    EXPECT_NE(notices[0].find("not drawn"), std::string::npos);
    EXPECT_TRUE(annotationNotices(v, {Camera{}}, a).empty());
    // Nothing drawn, not even the label.
    Image canvas(100, 100);
    drawAnnotations(canvas, v, p, a, text::Font(12));
    EXPECT_EQ(canvas.rgb, Image(100, 100).rgb);
}

TEST(Annotations, LettersAndBurnInAreDrawnWhereAsked) {
    const Volume v = ball(16, 8, 8, 8, 2);
    const Camera anterior = viewCamera(v, NamedView::Anterior);
    const text::Font font(14);
    auto bright = [](const Image& img, int x0, int y0, int x1, int y1) {
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) n += img.pixel(x, y)[0] > 128;
        return n;
    };
    Image none(200, 200);
    drawAnnotations(none, v, anterior, {}, font);
    EXPECT_EQ(bright(none, 0, 0, 200, 200), 0);

    Annotations marker;
    marker.orientationMarker = true;
    Image letters(200, 200);
    drawAnnotations(letters, v, anterior, marker, font);
    EXPECT_GT(bright(letters, 0, 85, 20, 115), 5);     // R, left middle
    EXPECT_GT(bright(letters, 180, 85, 200, 115), 5);  // L, right middle
    EXPECT_GT(bright(letters, 90, 0, 110, 20), 5);     // S, top
    EXPECT_GT(bright(letters, 90, 180, 110, 200), 5);  // I, bottom
    EXPECT_EQ(bright(letters, 30, 30, 170, 170), 0);   // the middle stays the render's
    // A bottom margin lifts the bottom letter above it.
    marker.bottomMargin = 40;
    Image lifted(200, 200);
    drawAnnotations(lifted, v, anterior, marker, font);
    EXPECT_EQ(bright(lifted, 0, 160, 200, 200), 0);
    EXPECT_GT(bright(lifted, 90, 140, 110, 160), 5);

    Annotations burn;
    burn.burnIn = {"Name: Doe^John"};
    Image text(200, 200);
    drawAnnotations(text, v, anterior, burn, font);
    EXPECT_GT(bright(text, 0, 0, 120, 25), 20);
    EXPECT_EQ(bright(text, 0, 30, 200, 200), 0);
    // With the letters, the lines start below the top letter's row: a long one cannot hide it.
    burn.burnIn = {"Name: a long name across the top letter"};
    burn.orientationMarker = true;
    Image both(200, 200);
    drawAnnotations(both, v, anterior, burn, font);
    const int row = 4 + font.measure("M").height() + 1;
    for (int y = 0; y < row; ++y)
        for (int x = 0; x < 200; ++x)
            ASSERT_EQ(both.pixel(x, y)[0], letters.pixel(x, y)[0]) << x << "," << y;
    EXPECT_GT(bright(both, 0, row, 200, row + 20), 20);
}

}  // namespace
}  // namespace tfs
