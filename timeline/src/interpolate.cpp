// Resampling onto a common grid is what lets TFs with different point counts interpolate: each
// TF is evaluated at every position either of them defines, then the values are mixed.
#include "tfs/timeline/interpolate.h"

#include <algorithm>
#include <cmath>

#include "tfs/core/error.h"

namespace tfs::timeline {

double ease(Easing easing, double t) {
    t = std::clamp(t, 0.0, 1.0);
    switch (easing) {
        case Easing::Smoothstep:
            return t * t * (3.0 - 2.0 * t);
        case Easing::EaseIn:
            return t * t;
        case Easing::EaseOut:
            return 1.0 - (1.0 - t) * (1.0 - t);
        default:
            return t;
    }
}

std::vector<double> unionGrid(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> grid = a;
    grid.insert(grid.end(), b.begin(), b.end());
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
    return grid;
}

TransferFunction1D lerp(const TransferFunction1D& a, const TransferFunction1D& b, double t) {
    auto xs = [](const auto& points) {
        std::vector<double> x;
        for (const auto& p : points) x.push_back(p.x);
        return x;
    };
    TransferFunction1D out;
    out.name = a.name;
    out.colorSpace = a.colorSpace;
    for (double x : unionGrid(xs(a.color), xs(b.color))) {
        const Rgb ca = a.colorAt(x), cb = b.colorAt(x);
        Rgb c;
        for (int k = 0; k < 3; ++k) c[k] = static_cast<float>((1.0 - t) * ca[k] + t * cb[k]);
        out.color.push_back({x, c});
    }
    for (double x : unionGrid(xs(a.opacity), xs(b.opacity)))
        out.opacity.push_back({x, (1.0 - t) * a.opacityAt(x) + t * b.opacityAt(x)});
    return out;
}

TransferFunction2D lerp(const TransferFunction2D& a, const TransferFunction2D& b, double t) {
    TransferFunction2D out;
    out.name = a.name;
    if (a.widgets.size() == b.widgets.size()) {
        auto mix = [t](double x, double y) { return (1.0 - t) * x + t * y; };
        for (std::size_t i = 0; i < a.widgets.size(); ++i) {
            const TriangleWidget& wa = a.widgets[i];
            const TriangleWidget& wb = b.widgets[i];
            TriangleWidget w;
            w.value = mix(wa.value, wb.value);
            w.width = mix(wa.width, wb.width);
            w.height = mix(wa.height, wb.height);
            w.baseWidth = std::min(mix(wa.baseWidth, wb.baseWidth), w.width);
            for (int k = 0; k < 3; ++k) w.rgb[k] = static_cast<float>(mix(wa.rgb[k], wb.rgb[k]));
            w.maxOpacity = mix(wa.maxOpacity, wb.maxOpacity);
            out.widgets.push_back(w);
        }
        return out;
    }
    for (TriangleWidget w : a.widgets) {
        w.maxOpacity *= 1.0 - t;
        out.widgets.push_back(w);
    }
    for (TriangleWidget w : b.widgets) {
        w.maxOpacity *= t;
        out.widgets.push_back(w);
    }
    return out;
}

TransferFunction lerp(const TransferFunction& a, const TransferFunction& b, double t) {
    if (is2D(a) != is2D(b))
        throw InputError("", "cannot interpolate a 1D transfer function with a 2D one");
    if (is2D(a)) return lerp(std::get<TransferFunction2D>(a), std::get<TransferFunction2D>(b), t);
    return lerp(std::get<TransferFunction1D>(a), std::get<TransferFunction1D>(b), t);
}

Camera lerp(const Camera& a, const Camera& b, double t) {
    auto angle = [t](double x, double y) {
        double d = std::fmod(y - x, 360.0);
        if (d > 180.0) d -= 360.0;
        if (d < -180.0) d += 360.0;
        return x + t * d;
    };
    Camera c = a;
    c.azimuth = angle(a.azimuth, b.azimuth);
    c.elevation = (1.0 - t) * a.elevation + t * b.elevation;
    c.roll = angle(a.roll, b.roll);
    c.zoom = a.zoom * std::pow(b.zoom / a.zoom, t);
    c.viewAngle = (1.0 - t) * a.viewAngle + t * b.viewAngle;
    c.panX = (1.0 - t) * a.panX + t * b.panX;
    c.panY = (1.0 - t) * a.panY + t * b.panY;
    return c;
}

}  // namespace tfs::timeline
