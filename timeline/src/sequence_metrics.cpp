#include "tfs/timeline/sequence_metrics.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "tfs/core/error.h"
#include "tfs/edit/energy.h"
#include "tfs/similarity/metric.h"

namespace tfs::timeline {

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

double grain(const Image& image) {
    const int w = image.width, h = image.height;
    if (w < 3 || h < 3) return 0.0;
    std::vector<float> grey(std::size_t(w) * h);
    for (std::size_t p = 0; p < grey.size(); ++p) {
        const std::uint8_t* px = image.rgb.data() + 3 * p;
        grey[p] = 0.299f * px[0] + 0.587f * px[1] + 0.114f * px[2];
    }
    double sum = 0;
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            float mean = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) mean += grey[std::size_t(y + dy) * w + x + dx];
            const double r = grey[std::size_t(y) * w + x] - mean / 9.0f;
            sum += r * r;
        }
    return sum / (double(w - 2) * (h - 2));
}

SequenceMetrics measure(const Sequence& seq, const std::string& metricName, double tolerance) {
    const auto metric = makeMetric(parseEnergy(metricName).metric);
    SequenceMetrics out;
    out.tolerance = tolerance;
    // The keyframe images are the frames flagged keyframe, in order.
    std::vector<const Image*> keys;
    for (const Frame& f : seq.frames)
        if (f.keyframe) keys.push_back(&f.image);
    std::vector<std::unique_ptr<PreparedSource>> keySources;
    std::vector<double> keyGrain;
    for (const Image* k : keys) {
        keySources.push_back(metric->prepareSource(*k, nullptr));
        keyGrain.push_back(grain(*k));
    }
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
        if (k1 + 1 < keys.size()) {
            const double da = meanLabDifference(*keys[k1], f.image);
            const double db = meanLabDifference(f.image, *keys[k1 + 1]);
            m.progress = da + db > 0 ? da / (da + db) : f.alpha;
        }
        m.grain = grain(f.image);
        if (!f.keyframe) {
            errorSum += std::abs(m.s1 - m.target1) + std::abs(m.s2 - m.target2);
            errorCount += 2;
            const double reference =
                std::max(keyGrain[k1], keyGrain[std::min(k1 + 1, keys.size() - 1)]);
            m.grainRatio = reference > 0 ? m.grain / reference : (m.grain > 0 ? 1e9 : 1.0);
            out.maxGrainRatio = std::max(out.maxGrainRatio, m.grainRatio);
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
            if (m.s1 > prevS1 + tolerance || m.s2 < prevS2 - tolerance) {
                out.monotone = false;
                if (std::size_t(f.segment) >= out.segments.size())
                    out.segments.resize(f.segment + 1);
                out.segments[f.segment].monotone = false;
            }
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
    // Per segment: the steps from its opening keyframe to its closing one.
    std::size_t segments = keys.empty() ? 0 : keys.size() - 1;
    out.segments.resize(std::max(segments, out.segments.size()));
    for (std::size_t s = 0; s < segments; ++s) {
        std::vector<double> steps;
        double maxGrain = 0;
        for (std::size_t j = 1; j < out.frames.size(); ++j) {
            const FrameMetrics& f = out.frames[j];
            if (f.segment != int(s) || f.step == 0) continue;
            steps.push_back(f.labChange);
            if (!f.keyframe) maxGrain = std::max(maxGrain, f.grainRatio);
        }
        SegmentMetrics& sm = out.segments[s];
        sm.nonUniformity = coefficientOfVariation(steps);
        double total = 0, largest = 0;
        for (double d : steps) total += d, largest = std::max(largest, d);
        sm.maxStepShare = total > 0 ? largest / total : 0.0;
        sm.maxGrainRatio = maxGrain;
    }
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
               {"contour_change", f.contourChange ? json(*f.contourChange) : json(nullptr)},
               {"progress", f.progress},
               {"grain", f.grain},
               {"grain_ratio", f.grainRatio}};
        if (!f.note.empty()) j["note"] = f.note;
        frames.push_back(j);
    }
    json segments = json::array();
    for (const SegmentMetrics& s : m.segments)
        segments.push_back({{"non_uniformity", s.nonUniformity},
                            {"max_step_share", s.maxStepShare},
                            {"max_grain_ratio", s.maxGrainRatio},
                            {"monotone", s.monotone}});
    return json{{"non_uniformity", m.nonUniformity},
                {"mean_target_error", m.meanTargetError},
                {"monotone", m.monotone},
                {"monotone_tolerance", m.tolerance},
                {"max_grain_ratio", m.maxGrainRatio},
                {"segments", segments},
                {"frames", frames}}
               .dump(2) +
           "\n";
}

}  // namespace tfs::timeline
