#include "tfs/selection/masks.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "cv_bridge.h"
#include "tfs/core/error.h"

namespace tfs {

using namespace selection_detail;

Mask ellipseMask(int width, int height, const PixelRect& box) {
    // Validates the box exactly as rectangles are validated.
    (void)rectangleMask(width, height, box);
    const auto [x, y, w, h] = box;
    Mask m(width, height);
    const double cx = x + w / 2.0, cy = y + h / 2.0, rx = w / 2.0, ry = h / 2.0;
    for (int r = std::max(0, y); r < std::min(height, y + h); ++r) {
        const double dy = (r + 0.5 - cy) / ry;
        for (int c = std::max(0, x); c < std::min(width, x + w); ++c) {
            const double dx = (c + 0.5 - cx) / rx;
            if (dx * dx + dy * dy <= 1.0) m.values[std::size_t(r) * width + c] = 255;
        }
    }
    return m;
}

Mask strokeMask(int width, int height, const std::vector<PixelPoint>& points, int radius) {
    if (radius < 0) throw InputError("brush radius " + std::to_string(radius) + " is negative");
    if (points.empty()) throw InputError("a stroke needs at least one point");
    Mask m(width, height);
    if (radius == 0) {  // a one-pixel line: Bresenham leaves no gaps on diagonals
        cv::Mat canvas = view(m);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const PixelPoint& a = points[i];
            const PixelPoint& b = points[std::min(i + 1, points.size() - 1)];
            cv::line(canvas, {a.x, a.y}, {b.x, b.y}, cv::Scalar(255), 1, cv::LINE_8);
        }
        return m;
    }
    // A round brush: pixels within radius + 1/2 of a segment (so a straight stroke is exactly
    // 2 radius + 1 pixels wide). OpenCV's thick lines come out up to 2 px wider.
    const double reach = radius + 0.5;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const PixelPoint& a = points[i];
        const PixelPoint& b = points[std::min(i + 1, points.size() - 1)];
        const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
        for (int y = std::max(0, std::min(a.y, b.y) - radius);
             y <= std::min(height - 1, std::max(a.y, b.y) + radius); ++y)
            for (int x = std::max(0, std::min(a.x, b.x) - radius);
                 x <= std::min(width - 1, std::max(a.x, b.x) + radius); ++x) {
                const double t =
                    len2 > 0 ? std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0) : 0;
                const double ex = x - (a.x + t * dx), ey = y - (a.y + t * dy);
                if (ex * ex + ey * ey <= reach * reach) m.values[std::size_t(y) * width + x] = 255;
            }
    }
    return m;
}

Mask combineMasks(const Mask& a, const Mask& b, MaskOp op) {
    requireSize(b, a.width, a.height, "second mask", "first");
    Mask out(a.width, a.height);
    for (std::size_t i = 0; i < a.values.size(); ++i) {
        const int va = a.values[i], vb = b.values[i];
        switch (op) {
            case MaskOp::Add:
                out.values[i] = std::uint8_t(std::max(va, vb));
                break;
            case MaskOp::Subtract:
                out.values[i] = std::uint8_t(std::min(va, 255 - vb));
                break;
            case MaskOp::Intersect:
                out.values[i] = std::uint8_t(std::min(va, vb));
                break;
        }
    }
    return out;
}

Mask complementMask(const Mask& mask) {
    Mask out = mask;
    for (auto& v : out.values) v = std::uint8_t(255 - v);
    return out;
}

Mask featherMask(const Mask& mask, int radius) {
    if (radius < 0) throw InputError("feather radius " + std::to_string(radius) + " is negative");
    Mask hard = thresholdMask(mask, 1);
    if (radius == 0 || hard.empty()) return hard;
    // Distance from each selected pixel to the nearest unselected one and vice versa; both are
    // >= 1, so the boundary lies half a pixel from either side's first row.
    cv::Mat inside, outside;
    cv::distanceTransform(view(hard), inside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const Mask unselected = complementMask(hard);
    cv::distanceTransform(view(unselected), outside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    Mask out(mask.width, mask.height);
    for (int y = 0; y < mask.height; ++y)
        for (int x = 0; x < mask.width; ++x) {
            const std::size_t i = std::size_t(y) * mask.width + x;
            const double s =
                hard.values[i] ? inside.at<float>(y, x) - 0.5 : -(outside.at<float>(y, x) - 0.5);
            const double v = 127.5 + 127.5 * s / radius;
            out.values[i] = std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0)));
        }
    return out;
}

Mask thresholdMask(const Mask& mask, int level) {
    Mask out = mask;
    for (auto& v : out.values) v = v >= level ? 255 : 0;
    return out;
}

double maskIoU(const Mask& a, const Mask& b) {
    requireSize(b, a.width, a.height, "second mask", "first");
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
        both += a.values[i] && b.values[i];
        either += a.values[i] || b.values[i];
    }
    return either ? double(both) / double(either) : 1.0;
}

void saveMask(const std::filesystem::path& path, const Mask& mask) {
    // core's writePng(Mask) stores 0/255 only; grey RGB keeps a feathered ramp.
    Image grey(mask.width, mask.height);
    for (std::size_t i = 0; i < mask.values.size(); ++i)
        std::fill_n(grey.rgb.begin() + std::ptrdiff_t(3 * i), 3, mask.values[i]);
    writePng(path, grey);
}

Mask loadSoftMask(const std::filesystem::path& path) {
    const Image image = readPng(path);
    Mask out(image.width, image.height);
    for (std::size_t i = 0; i < out.values.size(); ++i) {
        const std::uint8_t* p = image.rgb.data() + 3 * i;
        out.values[i] = std::max({p[0], p[1], p[2]});
    }
    return out;
}

}  // namespace tfs
