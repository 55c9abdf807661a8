#pragma once
// How smooth a rendered sequence is (issue 5's comparison): per frame the similarity to the
// segment's keyframes against their targets, the change between consecutive frames in CIELAB
// and in contour similarity, and the non-uniformity of that change.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/color.h"
#include "tfs/core/image.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {

// CIELAB lives in the engine (tfs/core/color.h): the blend energy measures progress in it too.
using tfs::meanLabDifference;
using tfs::srgbToLab;
/// Coefficient of variation (population stddev / mean); 0 for fewer than 2 values or mean 0.
double coefficientOfVariation(const std::vector<double>& values);

/// Grain: the mean squared difference between the grey image and its 3 x 3 mean, the energy of
/// the finest detail, where a grainy TF (opacity oscillating along the value axis) shows as
/// speckle. Grey levels squared.
double grain(const Image& image);

struct FrameMetrics {
    int segment = 0, step = 0, steps = 1;
    bool keyframe = false;
    double s1 = 0, s2 = 0;                ///< S to the segment's first / second keyframe
    double ideal1 = 1, ideal2 = 0;        ///< (N - i) / N and i / N (eased)
    double target1 = 1, target2 = 0;      ///< what the frame aimed at
    double labChange = 0;                 ///< mean delta E from the previous frame (0 for frame 0)
    std::optional<double> contourChange;  ///< 1 - S(previous, this); empty when edge-free
    /// How far along the segment the frame lies on screen: dA / (dA + dB), d the mean delta E to
    /// the segment's first and second keyframe.
    double progress = 0;
    double grain = 0;       ///< grain(image)
    double grainRatio = 0;  ///< grain / the larger of the segment's keyframes' grain
    std::string note;
};

/// One segment's smoothness: what issue 11 asks of a tween.
struct SegmentMetrics {
    double nonUniformity = 0;  ///< CV of the segment's labChange steps
    double maxStepShare = 0;   ///< the largest step's share of the segment's total change
    double maxGrainRatio = 0;  ///< over the in-betweens (limit 1.2)
    bool monotone = true;
};

struct SequenceMetrics {
    std::vector<FrameMetrics> frames;
    double nonUniformity = 0;    ///< CV of labChange over frames 1..
    double meanTargetError = 0;  ///< mean |S - target| over the in-betweens, both keyframes
    bool monotone = true;        ///< within `tolerance` in every segment
    double tolerance = 0.02;
    std::vector<SegmentMetrics> segments;
    double maxGrainRatio = 0;  ///< over every in-between
};

/// Measures a sequence made by tweenAnimation; `metric` is an energy (tfs/edit/energy.h) or a
/// metric name, S is its image metric's. Throws InputError for an unknown name.
SequenceMetrics measure(const Sequence& sequence, const std::string& metric = "edge",
                        double tolerance = 0.02);

/// JSON text of the metrics (see docs/timeline.md).
std::string metricsJson(const SequenceMetrics& metrics);

}  // namespace tfs::timeline
