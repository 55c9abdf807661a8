#include "dicom_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tfs/core/error.h"
#include "tfs/core/huge_pages.h"
#include "tfs/core/vec3.h"

namespace tfs::io_detail {

namespace {

using Vec = Vec3;

std::string mm(double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3g mm", v);
    return t;
}

// Bilinear sample of a slice at (x, y) pixels; `fill` outside.
float sample(const std::vector<float>& s, int columns, int rows, double x, double y, float fill) {
    if (x < -1e-6 || y < -1e-6 || x > columns - 1 + 1e-6 || y > rows - 1 + 1e-6) return fill;
    x = std::clamp(x, 0.0, double(columns - 1));
    y = std::clamp(y, 0.0, double(rows - 1));
    const int x0 = std::min(static_cast<int>(x), std::max(columns - 2, 0));
    const int y0 = std::min(static_cast<int>(y), std::max(rows - 2, 0));
    const int x1 = std::min(x0 + 1, columns - 1), y1 = std::min(y0 + 1, rows - 1);
    const double fx = x - x0, fy = y - y0;
    const auto at = [&](int i, int j) { return double(s[std::size_t(j) * columns + i]); };
    return static_cast<float>((at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) +
                              (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy);
}

// Shifts every slice in its plane so that all share the first slice's in-plane position
// (dcm2niix's gantry-tilt correction). Returns the tilt in degrees, 0 when nothing moved.
double correctShear(SliceStack& stack, const Vec& normal, const std::vector<double>& depth,
                    float fill) {
    const Vec first = stack.slices.front().position;
    double worst = 0.0;
    std::vector<std::array<double, 2>> shift(stack.slices.size());
    for (std::size_t k = 0; k < stack.slices.size(); ++k) {
        const Vec d = minus(stack.slices[k].position, first);
        shift[k] = {dot(d, stack.row) / stack.columnSpacing,
                    dot(d, stack.column) / stack.rowSpacing};
        const double mmOff = std::hypot(dot(d, stack.row), dot(d, stack.column));
        worst = std::max(worst, mmOff - 1e-4 * std::abs(depth[k] - depth[0]));
    }
    if (worst <= 1e-3) return 0.0;
    const Vec lastOffset = minus(stack.slices.back().position, first);
    const double along = depth.back() - depth.front();
    const double across = std::hypot(dot(lastOffset, stack.row), dot(lastOffset, stack.column));
    for (std::size_t k = 0; k < stack.slices.size(); ++k) {
        auto& s = stack.slices[k];
        std::vector<float> out(s.values.size());
        for (int j = 0; j < stack.rows; ++j)
            for (int i = 0; i < stack.columns; ++i)
                out[std::size_t(j) * stack.columns + i] = sample(
                    s.values, stack.columns, stack.rows, i - shift[k][0], j - shift[k][1], fill);
        s.values = std::move(out);
        for (int c = 0; c < 3; ++c) s.position[c] = first[c] + (depth[k] - depth[0]) * normal[c];
    }
    return std::atan2(across, along) * 180.0 / std::numbers::pi;
}

}  // namespace

Volume stackToVolume(SliceStack stack, const std::string& file) {
    Volume v;
    const Vec normal = normalised(cross(stack.row, stack.column));
    auto& slices = stack.slices;
    std::stable_sort(slices.begin(), slices.end(), [&](const auto& a, const auto& b) {
        return dot(a.position, normal) < dot(b.position, normal);
    });
    std::vector<double> depth;
    for (const auto& s : slices) depth.push_back(dot(s.position, normal));
    double smallest = 0.0, largest = 0.0;
    std::size_t widest = 0;
    for (std::size_t k = 1; k < slices.size(); ++k) {
        const double step = depth[k] - depth[k - 1];
        if (step < 1e-3)
            throw InputError(file, "two DICOM slices lie at the same position (" +
                                       slices[k - 1].name + ", " + slices[k].name + ")");
        if (k == 1 || step < smallest) smallest = step;
        if (step > largest) {
            largest = step;
            widest = k;
        }
    }
    float fill = 0.0f;
    bool first = true;
    for (const auto& s : slices)
        for (float x : s.values) {
            fill = first ? x : std::min(fill, x);
            first = false;
        }
    const double tilt = correctShear(stack, normal, depth, fill);
    if (tilt > 0.0) {
        char t[200];
        std::snprintf(t, sizeof t,
                      "gantry tilt of %.3g degrees corrected: slices shifted in their plane onto "
                      "a regular grid",
                      tilt);
        v.notices.push_back(file + ": " + t);
    }

    int count = static_cast<int>(slices.size());
    double spacing = count > 1 ? (depth.back() - depth.front()) / (count - 1) : 1.0;
    const bool regular = count < 3 || largest - smallest <= 0.01 * smallest + 1e-3;
    if (!regular) {
        if (largest > kMaxGapRatio * smallest)
            throw InputError(
                file, "DICOM slices " + slices[widest - 1].name + " and " + slices[widest].name +
                          " lie " + mm(largest) + " apart, more than " +
                          std::to_string(static_cast<int>(kMaxGapRatio)) +
                          " times the smallest slice step (" + mm(smallest) + "): missing slices?");
        const double span = depth.back() - depth.front();
        count = static_cast<int>(std::ceil(span / smallest - 1e-6)) + 1;
        spacing = span / (count - 1);
        v.notices.push_back(file + ": DICOM slice spacing varies (" + mm(smallest) + " to " +
                            mm(largest) + "): resampled to " + std::to_string(count) + " slices " +
                            mm(spacing) + " apart");
    }
    v.dims = {stack.columns, stack.rows, count};
    v.spacing = {stack.columnSpacing, stack.rowSpacing, spacing};
    v.origin = slices.front().position;
    v.axes = {stack.row, stack.column, normal};
    v.orientationKnown = stack.orientationKnown;
    const std::size_t plane = std::size_t(stack.columns) * stack.rows;
    resizeForWriting(v.data, plane * count);
    std::size_t below = 0;
    for (int k = 0; k < count; ++k) {
        float* out = v.data.data() + plane * k;
        if (regular) {
            std::copy(slices[k].values.begin(), slices[k].values.end(), out);
            continue;
        }
        const double z = depth.front() + k * spacing;
        while (below + 2 < slices.size() && depth[below + 1] <= z) ++below;
        const double f =
            std::clamp((z - depth[below]) / (depth[below + 1] - depth[below]), 0.0, 1.0);
        const auto& a = slices[below].values;
        const auto& b = slices[below + 1].values;
        for (std::size_t p = 0; p < plane; ++p)
            out[p] = static_cast<float>(a[p] * (1.0 - f) + b[p] * f);
    }
    return v;
}

}  // namespace tfs::io_detail
