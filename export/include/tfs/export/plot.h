#pragma once
// Line plots of per-frame curves (similarity ramps, frame-to-frame change) as RGB images, with
// axis labels, tick values and a legend drawn with tfs/text/font.h.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tfs/core/image.h"

namespace tfs::video {

/// One curve: values at x = xStart, xStart + 1, ...; `label` goes into the legend (none when
/// empty). Colours are 8-bit RGB.
struct PlotSeries {
    std::vector<double> values;
    std::array<std::uint8_t, 3> rgb{0, 0, 0};
    bool dashed = false;
    std::string label;
};

struct PlotAxes {
    double yMin = 0, yMax = 1;
    double xStart = 0;  ///< the x value of each series' first sample
    std::string title, xLabel = "frame", yLabel;
};

/// The series as polylines with a marker per sample on white: axes with "nice" tick values
/// (1, 2 or 5 times a power of ten), light grid lines, the axis labels, the title above and a
/// legend to the right of the plot area. Values outside [yMin, yMax] are clamped. Throws Error
/// when no system font is found (tfs::text::defaultFontPath).
Image plot(const std::vector<PlotSeries>& series, const PlotAxes& axes, int width = 640,
           int height = 360);

/// Evenly spaced "nice" tick values covering [lo, hi] with about `count` intervals.
std::vector<double> niceTicks(double lo, double hi, int count);

}  // namespace tfs::video
