#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "tfs/core/error.h"
#include "tfs/selection/viewpoint.h"

namespace tfs {

Image viewpointSheet(const PreparedVolume& volume, const Lut& lut, const ViewpointResult& result,
                     int count, int tile, int columns, const RenderSettings& settings) {
    if (count < 1 || tile < 1 || columns < 1)
        throw InputError("contact sheet: count, tile size and columns must be at least 1");
    count = std::min<int>(count, static_cast<int>(result.ranked.size()));
    columns = std::min(columns, count);
    const int rows = (count + columns - 1) / columns, gap = 4;
    Image sheet(columns * tile + (columns - 1) * gap, rows * tile + (rows - 1) * gap);
    std::fill(sheet.rgb.begin(), sheet.rgb.end(), std::uint8_t(255));
    RenderSettings s = settings;
    s.width = s.height = tile;
    for (int i = 0; i < count; ++i) {
        Image view = render(volume, lut, result.ranked[i].camera, s);
        // Rank, score and camera in the corner, black under white so it reads on any image.
        cv::Mat rgb(tile, tile, CV_8UC3, view.rgb.data());
        char label[64];
        std::snprintf(label, sizeof label, "#%d %.3f", i + 1, result.ranked[i].score);
        char angles[64];
        std::snprintf(angles, sizeof angles, "az %.0f el %.0f", result.ranked[i].view.azimuth,
                      result.ranked[i].view.elevation);
        const double scale = std::max(0.3, tile / 300.0);
        for (const auto& [text, y] : {std::pair{label, 0.09}, std::pair{angles, 0.97}}) {
            const cv::Point at(3, static_cast<int>(y * tile));
            cv::putText(rgb, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 3, cv::LINE_AA);
            cv::putText(rgb, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {255, 255, 255}, 1,
                        cv::LINE_AA);
        }
        const int x0 = (i % columns) * (tile + gap), y0 = (i / columns) * (tile + gap);
        for (int y = 0; y < tile; ++y)
            std::copy_n(view.pixel(0, y), 3 * tile, sheet.pixel(x0, y0 + y));
    }
    return sheet;
}

}  // namespace tfs
