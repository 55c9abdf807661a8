#pragma once
// How smooth a rendered sequence is (issue 5's comparison): per frame the similarity to the
// segment's keyframes against their targets, the change between consecutive frames in CIELAB
// and in contour similarity, and the non-uniformity of that change.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/timeline/plot.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {

/// sRGB (8-bit, D65) to CIELAB.
std::array<double, 3> srgbToLab(std::uint8_t r, std::uint8_t g, std::uint8_t b);
/// Mean CIE76 delta E over the pixels. Throws Error when the sizes differ.
double meanLabDifference(const Image& a, const Image& b);
/// Coefficient of variation (population stddev / mean); 0 for fewer than 2 values or mean 0.
double coefficientOfVariation(const std::vector<double>& values);

struct FrameMetrics {
    int segment = 0, step = 0, steps = 1;
    bool keyframe = false;
    double s1 = 0, s2 = 0;                ///< S to the segment's first / second keyframe
    double ideal1 = 1, ideal2 = 0;        ///< (N - i) / N and i / N (eased)
    double target1 = 1, target2 = 0;      ///< what the frame aimed at
    double labChange = 0;                 ///< mean delta E from the previous frame (0 for frame 0)
    std::optional<double> contourChange;  ///< 1 - S(previous, this); empty when edge-free
    std::string note;
};

struct SequenceMetrics {
    std::vector<FrameMetrics> frames;
    double nonUniformity = 0;    ///< CV of labChange over frames 1..
    double meanTargetError = 0;  ///< mean |S - target| over the in-betweens, both keyframes
    bool monotone = true;        ///< within `tolerance` in every segment
    double tolerance = 0.02;
};

/// Measures a sequence made by tweenAnimation. Throws InputError for an unknown metric.
SequenceMetrics measure(const Sequence& sequence, const std::string& metric = "contour",
                        double tolerance = 0.02);

/// JSON text of the metrics (see docs/timeline.md).
std::string metricsJson(const SequenceMetrics& metrics);

}  // namespace tfs::timeline
