#include "tfs/render/annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tfs/core/error.h"

namespace tfs {
namespace {

using Vec = std::array<double, 3>;

// The renderer's frame for this volume (prepared_volume.cpp: centre of the box, radius of its
// bounding sphere); only directions and the view height matter here.
CameraFrame frameFor(const Volume& volume, const Camera& camera) {
    const double radius = volume.boundingRadius();
    return makeFrame(camera, {0, 0, 0}, radius > 0 ? radius : 0.5);
}

// A direction in the renderer's frame (voxel axes) as letters: patient ones through the axes,
// else the axes themselves.
std::string label(const Volume& volume, const Vec& v) {
    Vec d = v;
    if (volume.orientationKnown) {
        d = {0, 0, 0};
        for (int a = 0; a < 3; ++a)
            for (int k = 0; k < 3; ++k) d[k] += v[a] * volume.axes[a][k];
    }
    static const char* kPatient[3][2] = {{"L", "R"}, {"P", "A"}, {"S", "I"}};
    static const char* kAxes[3][2] = {{"+X", "-X"}, {"+Y", "-Y"}, {"+Z", "-Z"}};
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return std::abs(d[a]) > std::abs(d[b]); });
    // sin(22.5 deg): a second letter between two axes, as on an eight-point compass.
    constexpr double kMinor = 0.38268343236508984;
    std::string out;
    for (int i = 0; i < 3; ++i) {
        const int a = order[i];
        if (i > 0 && std::abs(d[a]) < kMinor) break;
        out += (volume.orientationKnown ? kPatient : kAxes)[a][d[a] < 0 ? 1 : 0];
    }
    return out;
}

Vec negated(const Vec& v) { return {-v[0], -v[1], -v[2]}; }

// Text in white over a one-pixel dark outline: legible on bone white and on black alike.
void outlined(Image& image, const text::Font& font, int x, int baseline, const std::string& s,
              text::Align align) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (dx != 0 || dy != 0) font.draw(image, x + dx, baseline + dy, s, {0, 0, 0}, align);
    font.draw(image, x, baseline, s, {255, 255, 255}, align);
}

void fillRect(Image& image, int x0, int y0, int x1, int y1, std::uint8_t v) {
    for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = p[1] = p[2] = v;
        }
}

}  // namespace

EdgeLabels edgeLabels(const Volume& volume, const Camera& camera) {
    const CameraFrame f = frameFor(volume, camera);
    EdgeLabels l;
    l.right = label(volume, f.right);
    l.left = label(volume, negated(f.right));
    l.top = label(volume, f.up);
    l.bottom = label(volume, negated(f.up));
    l.patientFrame = volume.orientationKnown;
    return l;
}

double millimetresPerPixel(const Volume& volume, const Camera& camera, int height) {
    if (camera.projection == Projection::Perspective)
        throw InputError("a perspective view has no single scale (it varies with depth)");
    if (height < 1) throw InputError("image height must be at least 1 pixel");
    return 2.0 * frameFor(volume, camera).halfHeight / height;
}

std::optional<ScaleBar> scaleBar(const Volume& volume, const Camera& camera, int width,
                                 int height) {
    if (camera.projection == Projection::Perspective) return std::nullopt;
    if (width < 1) throw InputError("image width must be at least 1 pixel");
    const double mmpp = millimetresPerPixel(volume, camera, height);
    const double longest = 0.25 * width * mmpp;
    double decade = std::pow(10.0, std::floor(std::log10(longest)));
    ScaleBar bar;
    for (double step : {5.0, 2.0, 1.0})
        if (step * decade <= longest * (1 + 1e-12)) {
            bar.millimetres = step * decade;
            break;
        }
    if (bar.millimetres == 0) bar.millimetres = decade;  // rounding at a power of ten
    bar.pixels = bar.millimetres / mmpp;
    return bar;
}

std::vector<std::string> annotationNotices(const Volume& volume, const std::vector<Camera>& cameras,
                                           const Annotations& annotations) {
    std::vector<std::string> out;
    if (annotations.orientationMarker && !volume.orientationKnown)
        out.push_back("orientation marker: " + volume.source +
                      " has no patient frame; the letters name the volume axes (+X, -Y, ...)");
    if (annotations.scaleBar) {
        const auto perspective = std::count_if(cameras.begin(), cameras.end(), [](const Camera& c) {
            return c.projection == Projection::Perspective;
        });
        if (perspective > 0)
            out.push_back(std::string("scale bar: not drawn on ") +
                          (perspective == static_cast<long>(cameras.size()) ? "this" : "its") +
                          " perspective view" + (cameras.size() > 1 ? "s" : "") +
                          " (the scale varies with depth)");
    }
    return out;
}

int annotationFontHeight(int width, int height) {
    return std::max(10, static_cast<int>(std::lround(std::min(width, height) / 24.0)));
}

void drawAnnotations(Image& image, const Volume& volume, const Camera& camera,
                     const Annotations& annotations, const text::Font& font) {
    if (!annotations.any() || image.empty()) return;
    const int w = image.width, h = image.height;
    const int margin = std::max(3, font.pixelHeight() / 3);
    const int bottom = h - std::clamp(annotations.bottomMargin, 0, h);
    const text::TextExtent m = font.measure("M");
    if (annotations.orientationMarker) {
        const EdgeLabels l = edgeLabels(volume, camera);
        const int middle = (h + m.ascent - m.descent) / 2;
        outlined(image, font, margin, middle, l.left, text::Align::Left);
        outlined(image, font, w - margin, middle, l.right, text::Align::Right);
        outlined(image, font, w / 2, margin + m.ascent, l.top, text::Align::Center);
        outlined(image, font, w / 2, bottom - margin - m.descent, l.bottom, text::Align::Center);
    }
    if (annotations.scaleBar) {
        if (const auto bar = scaleBar(volume, camera, w, h)) {
            const int length = static_cast<int>(std::lround(bar->pixels));
            const int thick = std::max(2, font.pixelHeight() / 6);
            const int x1 = w - margin, x0 = x1 - length;
            const int y1 = bottom - margin, y0 = y1 - thick;
            // A dark rim, then the bar: its white part is exactly `length` pixels long.
            fillRect(image, x0 - 1, y0 - 1, x1 + 1, y1 + 1, 0);
            fillRect(image, x0, y0, x1, y1, 255);
            char text[32];
            std::snprintf(text, sizeof text, "%g mm", bar->millimetres);
            outlined(image, font, (x0 + x1) / 2, y0 - 2 - m.descent - 1, text, text::Align::Center);
        }
    }
    // Below the top letter's row when there is one: a long line would run into it.
    int baseline = margin + m.ascent + (annotations.orientationMarker ? m.height() + 2 : 0);
    for (const std::string& line : annotations.burnIn) {
        outlined(image, font, margin, baseline, line, text::Align::Left);
        baseline += m.height() + 2;
    }
}

}  // namespace tfs
