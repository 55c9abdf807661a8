#include "tfs/export/run_plots.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "tfs/export/plot.h"

namespace tfs::video {

Image similarityPlot(const timeline::SequenceMetrics& metrics, const std::string& title) {
    std::vector<double> s1, s2, t1, t2;
    for (const timeline::FrameMetrics& f : metrics.frames) {
        s1.push_back(f.s1);
        s2.push_back(f.s2);
        t1.push_back(f.target1);
        t2.push_back(f.target2);
    }
    PlotAxes axes;
    axes.title = title;
    axes.yLabel = "similarity S";
    return plot({{t1, {240, 150, 150}, true, "target, previous"},
                 {t2, {150, 150, 240}, true, "target, next"},
                 {s1, {200, 30, 30}, false, "S to previous keyframe"},
                 {s2, {30, 30, 200}, false, "S to next keyframe"}},
                axes);
}

Image changePlot(const std::vector<const timeline::SequenceMetrics*>& runs,
                 const std::vector<std::string>& names) {
    static const std::array<std::array<std::uint8_t, 3>, 4> colours{
        {{230, 120, 0}, {0, 150, 60}, {120, 0, 180}, {0, 0, 0}}};
    std::vector<PlotSeries> series;
    double top = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        PlotSeries p;
        p.rgb = colours[r % colours.size()];
        for (std::size_t j = 1; j < runs[r]->frames.size(); ++j) {
            p.values.push_back(runs[r]->frames[j].labChange);
            top = std::max(top, runs[r]->frames[j].labChange);
        }
        if (r < names.size()) {
            char cv[48];
            std::snprintf(cv, sizeof cv, " (CV %.2f)", runs[r]->nonUniformity);
            p.label = names[r] + cv;
        }
        series.push_back(p);
    }
    PlotAxes axes;
    axes.yMax = top > 0 ? top * 1.05 : 1.0;
    axes.xStart = 1;
    axes.title = "Change between consecutive frames";
    axes.xLabel = "frame (change from the frame before)";
    axes.yLabel = "mean delta E (CIELAB)";
    return plot(series, axes);
}

}  // namespace tfs::video
