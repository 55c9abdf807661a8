#include "superpixels.h"

#include <algorithm>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace tfs::selection_detail {

namespace {

float distance2(const cv::Vec3b& c, const std::array<float, 3>& m) {
    const float d0 = c[0] - m[0], d1 = c[1] - m[1], d2 = c[2] - m[2];
    return d0 * d0 + d1 * d1 + d2 * d2;
}

}  // namespace

Superpixels makeSuperpixels(const cv::Mat& bgr, int cell) {
    const int w = bgr.cols, h = bgr.rows;
    cv::Mat grey, gx, gy, magnitude;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::GaussianBlur(grey, grey, cv::Size(3, 3), 0);
    cv::Sobel(grey, gx, CV_32F, 1, 0);
    cv::Sobel(grey, gy, CV_32F, 0, 1);
    cv::magnitude(gx, gy, magnitude);

    cv::Mat markers = cv::Mat::zeros(h, w, CV_32S);
    int seeds = 0;
    for (int y0 = 0; y0 < h; y0 += cell)
        for (int x0 = 0; x0 < w; x0 += cell) {
            cv::Point best(x0, y0);
            float lowest = magnitude.at<float>(y0, x0);
            for (int y = y0; y < std::min(h, y0 + cell); ++y)
                for (int x = x0; x < std::min(w, x0 + cell); ++x)
                    if (magnitude.at<float>(y, x) < lowest) {
                        lowest = magnitude.at<float>(y, x);
                        best = {x, y};
                    }
            markers.at<int>(best) = ++seeds;
        }
    cv::watershed(bgr, markers);

    Superpixels s;
    s.width = w;
    s.height = h;
    s.label.assign(std::size_t(w) * h, -1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int m = markers.at<int>(y, x);
            if (m > 0) s.label[std::size_t(y) * w + x] = m - 1;
        }
    // Region means first (without the watershed lines), then each line pixel joins the
    // neighbouring region whose mean is nearest its colour; repeat for lines two pixels wide.
    s.mean.assign(seeds, {0, 0, 0});
    s.size.assign(seeds, 0);
    std::vector<std::array<double, 3>> sum(seeds, {0, 0, 0});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (const int l = s.label[std::size_t(y) * w + x]; l >= 0) {
                const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
                for (int q = 0; q < 3; ++q) sum[l][q] += c[q];
                ++s.size[l];
            }
    for (int l = 0; l < seeds; ++l)
        for (int q = 0; q < 3; ++q)
            s.mean[l][q] = s.size[l] ? static_cast<float>(sum[l][q] / s.size[l]) : 0.0f;
    for (bool unassigned = true; unassigned;) {
        unassigned = false;
        std::vector<int> next = s.label;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const std::size_t i = std::size_t(y) * w + x;
                if (s.label[i] >= 0) continue;
                const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
                float best = -1;
                for (const auto& [dx, dy] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    const int l = s.label[std::size_t(ny) * w + nx];
                    if (l < 0) continue;
                    const float d = distance2(c, s.mean[l]);
                    if (best < 0 || d < best) best = d, next[i] = l;
                }
                unassigned |= next[i] < 0;
            }
        s.label.swap(next);
    }
    // The means again, now over every pixel.
    std::fill(s.size.begin(), s.size.end(), 0);
    std::fill(sum.begin(), sum.end(), std::array<double, 3>{0, 0, 0});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int l = s.label[std::size_t(y) * w + x];
            const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
            for (int q = 0; q < 3; ++q) sum[l][q] += c[q];
            ++s.size[l];
        }
    for (int l = 0; l < seeds; ++l)
        for (int q = 0; q < 3; ++q) s.mean[l][q] = static_cast<float>(sum[l][q] / s.size[l]);

    // Borders: every 4-connected pair of pixels in different regions, counted per region pair.
    std::vector<std::uint64_t> pairs;
    const auto key = [](int a, int b) {
        return (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int l = s.label[std::size_t(y) * w + x];
            if (x + 1 < w && s.label[std::size_t(y) * w + x + 1] != l)
                pairs.push_back(key(l, s.label[std::size_t(y) * w + x + 1]));
            if (y + 1 < h && s.label[std::size_t(y + 1) * w + x] != l)
                pairs.push_back(key(l, s.label[std::size_t(y + 1) * w + x]));
        }
    std::sort(pairs.begin(), pairs.end());
    for (std::size_t i = 0; i < pairs.size();) {
        std::size_t j = i;
        while (j < pairs.size() && pairs[j] == pairs[i]) ++j;
        const int a = int(pairs[i] >> 32), b = int(pairs[i] & 0xffffffffu);
        float c2 = 0;
        for (int q = 0; q < 3; ++q)
            c2 += (s.mean[a][q] - s.mean[b][q]) * (s.mean[a][q] - s.mean[b][q]);
        s.borders.push_back({a, b, float(j - i), c2});
        i = j;
    }
    return s;
}

}  // namespace tfs::selection_detail
