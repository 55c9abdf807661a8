#pragma once
// Watershed over-segmentation for lazy snapping (Li et al. 2004's pre-segmentation): small
// regions whose borders follow the image's edges, and the graph of which regions touch.
#include <array>
#include <opencv2/core.hpp>
#include <vector>

namespace tfs::selection_detail {

struct Superpixels {
    int width = 0, height = 0;
    std::vector<int> label;                  ///< per pixel, 0 .. count() - 1
    std::vector<std::array<float, 3>> mean;  ///< mean BGR per region
    std::vector<int> size;                   ///< pixels per region
    struct Border {
        int a, b;       ///< regions, a < b
        float length;   ///< 4-connected pixel pairs across the border
        float colour2;  ///< squared distance of the two regions' mean colours
    };
    std::vector<Border> borders;

    [[nodiscard]] int count() const { return static_cast<int>(size.size()); }
};

/// Seeds one watershed marker per cell x cell block (at its lowest-gradient pixel, so seeds stay
/// off edges), floods, and gives the watershed lines to their most similar neighbour.
Superpixels makeSuperpixels(const cv::Mat& bgr, int cell);

}  // namespace tfs::selection_detail
