#include "tfs/timeline/sequence_metrics.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "tfs/core/error.h"
#include "tfs/similarity/metric.h"

namespace tfs::timeline {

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

double coefficientOfVariation(const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    double mean = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    if (mean <= 0) return 0.0;
    double var = 0;
    for (double x : v) var += (x - mean) * (x - mean);
    return std::sqrt(var / static_cast<double>(v.size())) / mean;
}

SequenceMetrics measure(const Sequence& seq, const std::string& metricName, double tolerance) {
    const auto metric = makeMetric(metricName);
    SequenceMetrics out;
    out.tolerance = tolerance;
    // The keyframe images are the frames flagged keyframe, in order.
    std::vector<const Image*> keys;
    for (const Frame& f : seq.frames)
        if (f.keyframe) keys.push_back(&f.image);
    std::vector<std::unique_ptr<PreparedSource>> keySources;
    for (const Image* k : keys) keySources.push_back(metric->prepareSource(*k, nullptr));
    auto score = [&](std::size_t key, const PreparedTarget& t) {
        return keySources[key]->scorable() ? metric->score(*keySources[key], t) : 0.0;
    };
    double errorSum = 0;
    int errorCount = 0;
    std::vector<double> changes;
    double prevS1 = 1, prevS2 = 0;
    int prevSegment = -1;
    for (std::size_t j = 0; j < seq.frames.size(); ++j) {
        const Frame& f = seq.frames[j];
        FrameMetrics m;
        m.segment = f.segment;
        m.step = f.step;
        m.steps = f.steps;
        m.keyframe = f.keyframe;
        m.ideal1 = 1.0 - f.alpha;
        m.ideal2 = f.alpha;
        m.target1 = f.target1;
        m.target2 = f.target2;
        m.note = f.note;
        const auto target = metric->prepareTarget(f.image);
        const std::size_t k1 = static_cast<std::size_t>(f.segment);
        m.s1 = score(k1, *target);
        m.s2 = k1 + 1 < keySources.size() ? score(k1 + 1, *target) : 0.0;
        if (!f.keyframe) {
            errorSum += std::abs(m.s1 - m.target1) + std::abs(m.s2 - m.target2);
            errorCount += 2;
        }
        // Segment-wise monotonicity: S to the first keyframe never rises, to the second never
        // falls; each segment's comparison starts at its opening keyframe.
        if (f.step > 0) {
            if (f.segment != prevSegment) {
                const auto first = metric->prepareTarget(*keys[k1]);
                prevS1 = score(k1, *first);
                prevS2 = k1 + 1 < keySources.size() ? score(k1 + 1, *first) : 0.0;
                prevSegment = f.segment;
            }
            if (m.s1 > prevS1 + tolerance || m.s2 < prevS2 - tolerance) out.monotone = false;
            prevS1 = m.s1;
            prevS2 = m.s2;
        }
        if (j > 0) {
            const Image& prev = seq.frames[j - 1].image;
            m.labChange = meanLabDifference(prev, f.image);
            changes.push_back(m.labChange);
            const auto src = metric->prepareSource(prev, nullptr);
            if (src->scorable()) m.contourChange = 1.0 - metric->score(*src, *target);
        }
        out.frames.push_back(m);
    }
    out.nonUniformity = coefficientOfVariation(changes);
    out.meanTargetError = errorCount > 0 ? errorSum / errorCount : 0.0;
    return out;
}

std::string metricsJson(const SequenceMetrics& m) {
    using nlohmann::json;
    json frames = json::array();
    for (const FrameMetrics& f : m.frames) {
        json j{{"segment", f.segment},
               {"step", f.step},
               {"steps", f.steps},
               {"keyframe", f.keyframe},
               {"s_prev_keyframe", f.s1},
               {"s_next_keyframe", f.s2},
               {"ideal_prev", f.ideal1},
               {"ideal_next", f.ideal2},
               {"target_prev", f.target1},
               {"target_next", f.target2},
               {"lab_change", f.labChange},
               {"contour_change", f.contourChange ? json(*f.contourChange) : json(nullptr)}};
        if (!f.note.empty()) j["note"] = f.note;
        frames.push_back(j);
    }
    return json{{"non_uniformity", m.nonUniformity},
                {"mean_target_error", m.meanTargetError},
                {"monotone", m.monotone},
                {"monotone_tolerance", m.tolerance},
                {"frames", frames}}
               .dump(2) +
           "\n";
}

}  // namespace tfs::timeline
