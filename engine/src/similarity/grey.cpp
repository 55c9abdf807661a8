#include "tfs/similarity/grey.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace tfs {
namespace {

// A view, not a copy: OpenCV writes straight into the GreyImage's buffer.
cv::Mat view(GreyImage& grey) { return {grey.height, grey.width, CV_8UC1, grey.values.data()}; }

}  // namespace

GreyImage toGrey(const Image& image) {
    GreyImage grey(image.width, image.height);
    if (image.empty()) return grey;
    const cv::Mat rgb(image.height, image.width, CV_8UC3,
                      const_cast<std::uint8_t*>(image.rgb.data()));
    cv::Mat out = view(grey);
    cv::cvtColor(rgb, out, cv::COLOR_RGB2GRAY);
    return grey;
}

GreyImage cannyEdges(const GreyImage& grey, double lowThreshold, double highThreshold) {
    GreyImage edges(grey.width, grey.height);
    if (grey.values.empty()) return edges;
    cv::Mat out = view(edges);
    const cv::Mat in(grey.height, grey.width, CV_8UC1,
                     const_cast<std::uint8_t*>(grey.values.data()));
    cv::Canny(in, out, lowThreshold, highThreshold, 3, false);
    return edges;
}

std::vector<std::int32_t> edgeIndices(const GreyImage& edges, const Mask* mask) {
    std::vector<std::int32_t> indices;
    const std::size_t n = edges.values.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (edges.values[i] != 0 && (mask == nullptr || mask->values[i] != 0))
            indices.push_back(static_cast<std::int32_t>(i));
    }
    return indices;
}

}  // namespace tfs
