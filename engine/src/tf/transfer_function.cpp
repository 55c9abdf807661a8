#include "tfs/tf/transfer_function.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "tf_internal.h"
#include "tfs/core/error.h"

namespace tfs {

namespace {

// upper_bound, so that at a repeated x (a step) the later point wins: the TF is right-continuous.
template <typename Point>
std::size_t segmentEnd(const std::vector<Point>& points, double x) {
    auto it = std::upper_bound(points.begin(), points.end(), x,
                               [](double v, const Point& p) { return v < p.x; });
    return static_cast<std::size_t>(it - points.begin());
}

// Shortest form that reads back as the same number: "0.8", not "0.80000000000000004"; floats
// (colours) are printed as floats so 1.01f stays "1.01".
template <typename T>
std::string num(T v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

[[noreturn]] void fail(const std::string& what, const std::string& problem) {
    throw InputError(what, problem);
}

template <typename T>
void checkUnit(const std::string& what, const std::string& where, const char* field, T v) {
    if (!std::isfinite(v)) fail(what, where + ": " + field + " is not a finite number");
    if (v < 0.0 || v > 1.0) fail(what, where + ": " + field + " " + num(v) + " is outside [0, 1]");
}

void checkRgb(const std::string& what, const std::string& where, const Rgb& rgb) {
    static constexpr const char* kChannel[3] = {"red", "green", "blue"};
    for (int c = 0; c < 3; ++c) checkUnit(what, where, kChannel[c], rgb[c]);
}

template <typename Point>
void checkSorted(const std::string& what, const std::string& list, const std::vector<Point>& pts) {
    if (pts.empty()) fail(what, list + " list is empty");
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const std::string where = list + " point " + std::to_string(i);
        if (!std::isfinite(pts[i].x)) fail(what, where + ": x is not a finite number");
        if (i > 0 && pts[i].x < pts[i - 1].x)
            fail(what, where + ": x " + num(pts[i].x) + " is below the previous point's " +
                           num(pts[i - 1].x) + " (points must be sorted by x)");
    }
}

}  // namespace

Rgb TransferFunction1D::colorAt(double x) const {
    if (color.empty()) return {0.0f, 0.0f, 0.0f};
    const std::size_t i = segmentEnd(color, x);
    if (i == 0) return color.front().rgb;
    if (i == color.size()) return color.back().rgb;
    const ColorPoint& a = color[i - 1];
    const ColorPoint& b = color[i];
    const double t = detail::segmentParameter(a.x, b.x, x);
    Rgb out;
    for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(detail::lerp(a.rgb[c], b.rgb[c], t));
    return out;
}

double TransferFunction1D::opacityAt(double x) const {
    if (opacity.empty()) return 0.0;
    const std::size_t i = segmentEnd(opacity, x);
    if (i == 0) return opacity.front().alpha;
    if (i == opacity.size()) return opacity.back().alpha;
    const OpacityPoint& a = opacity[i - 1];
    const OpacityPoint& b = opacity[i];
    return detail::lerp(a.alpha, b.alpha, detail::segmentParameter(a.x, b.x, x));
}

double TriangleWidget::opacityAt(double v, double g) const {
    if (!(g >= 0.0 && g <= height)) return 0.0;
    const double halfWidth = 0.5 * baseWidth + 0.5 * (width - baseWidth) * (g / height);
    const double d = std::abs(v - value);
    // The apex of a true triangle has zero width: only the centre line itself is inside.
    if (halfWidth <= 0.0) return d == 0.0 ? maxOpacity : 0.0;
    return d >= halfWidth ? 0.0 : maxOpacity * (1.0 - d / halfWidth);
}

double TransferFunction2D::opacityAt(double v, double g) const {
    double transparency = 1.0;
    for (const TriangleWidget& w : widgets) transparency *= 1.0 - w.opacityAt(v, g);
    return 1.0 - transparency;
}

std::array<float, 4> TransferFunction2D::rgbaAt(double v, double g) const {
    double transparency = 1.0;
    double weight = 0.0;
    double sum[3] = {0.0, 0.0, 0.0};
    for (const TriangleWidget& w : widgets) {
        const double a = w.opacityAt(v, g);
        if (a <= 0.0) continue;
        transparency *= 1.0 - a;
        weight += a;
        for (int c = 0; c < 3; ++c) sum[c] += a * w.rgb[c];
    }
    if (weight <= 0.0) return {0.0f, 0.0f, 0.0f, 0.0f};
    return {static_cast<float>(sum[0] / weight), static_cast<float>(sum[1] / weight),
            static_cast<float>(sum[2] / weight), static_cast<float>(1.0 - transparency)};
}

void validate(const TransferFunction1D& tf, const std::string& what) {
    checkSorted(what, "colour", tf.color);
    checkSorted(what, "opacity", tf.opacity);
    for (std::size_t i = 0; i < tf.color.size(); ++i)
        checkRgb(what, "colour point " + std::to_string(i), tf.color[i].rgb);
    for (std::size_t i = 0; i < tf.opacity.size(); ++i) {
        const std::string where = "opacity point " + std::to_string(i);
        checkUnit(what, where, "opacity", tf.opacity[i].alpha);
        checkUnit(what, where, "midpoint", tf.opacity[i].midpoint);
        checkUnit(what, where, "sharpness", tf.opacity[i].sharpness);
    }
}

void validate(const TransferFunction2D& tf, const std::string& what) {
    if (tf.widgets.empty()) fail(what, "2D transfer function has no widgets");
    for (std::size_t i = 0; i < tf.widgets.size(); ++i) {
        const TriangleWidget& w = tf.widgets[i];
        const std::string where = "widget " + std::to_string(i);
        const double geometry[4] = {w.value, w.width, w.height, w.baseWidth};
        static constexpr const char* kNames[4] = {"value", "width", "height", "baseWidth"};
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(geometry[k]))
                fail(what, where + ": " + kNames[k] + " is not finite");
        if (w.width <= 0.0) fail(what, where + ": width " + num(w.width) + " must be > 0");
        if (w.height <= 0.0) fail(what, where + ": height " + num(w.height) + " must be > 0");
        if (w.baseWidth < 0.0 || w.baseWidth > w.width)
            fail(what, where + ": baseWidth " + num(w.baseWidth) + " is outside [0, width " +
                           num(w.width) + "]");
        checkRgb(what, where, w.rgb);
        checkUnit(what, where, "opacity", w.maxOpacity);
    }
}

void validate(const TransferFunction& tf, const std::string& what) {
    std::visit([&](const auto& t) { validate(t, what); }, tf);
}

}  // namespace tfs
