#include "tfs/core/color.h"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tfs/core/error.h"

namespace tfs {

std::array<double, 3> srgbToLab(std::uint8_t r8, std::uint8_t g8, std::uint8_t b8) {
    auto linear = [](std::uint8_t v) {
        const double c = v / 255.0;
        return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    };
    const double r = linear(r8), g = linear(g8), b = linear(b8);
    // sRGB -> XYZ (D65), normalised by the D65 white.
    const double x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
    const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    const double z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
    auto f = [](double t) {
        constexpr double d = 6.0 / 29.0;
        return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
    };
    const double fx = f(x), fy = f(y), fz = f(z);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

double meanLabDifference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw Error("meanLabDifference: images differ in size");
    const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
    if (n == 0) return 0.0;
    double sum = 0;
    for (std::size_t p = 0; p < n; ++p) {
        const std::uint8_t* pa = a.rgb.data() + 3 * p;
        const std::uint8_t* pb = b.rgb.data() + 3 * p;
        if (pa[0] == pb[0] && pa[1] == pb[1] && pa[2] == pb[2]) continue;
        const auto la = srgbToLab(pa[0], pa[1], pa[2]), lb = srgbToLab(pb[0], pb[1], pb[2]);
        sum += std::sqrt((la[0] - lb[0]) * (la[0] - lb[0]) + (la[1] - lb[1]) * (la[1] - lb[1]) +
                         (la[2] - lb[2]) * (la[2] - lb[2]));
    }
    return sum / static_cast<double>(n);
}

std::vector<float> toLab(const Image& image) {
    std::vector<float> out(std::size_t(image.width) * image.height * 3);
    if (image.empty()) return out;
    const cv::Mat rgb(image.height, image.width, CV_8UC3,
                      const_cast<std::uint8_t*>(image.rgb.data()));
    cv::Mat lab;
    cv::cvtColor(rgb, lab, cv::COLOR_RGB2Lab);
    // OpenCV's 8-bit Lab: L * 255 / 100, a + 128, b + 128.
    const std::uint8_t* p = lab.ptr<std::uint8_t>();
    for (std::size_t i = 0; i < out.size(); i += 3) {
        out[i] = p[i] * (100.0f / 255.0f);
        out[i + 1] = p[i + 1] - 128.0f;
        out[i + 2] = p[i + 2] - 128.0f;
    }
    return out;
}

}  // namespace tfs
