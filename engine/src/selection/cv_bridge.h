#pragma once
// Views of tfs images as OpenCV matrices (private to the selection module).
#include <opencv2/core.hpp>
#include <string>

#include "tfs/core/error.h"
#include "tfs/core/image.h"

namespace tfs::selection_detail {

/// The image as an OpenCV BGR matrix (a copy: OpenCV's colour code expects BGR order).
inline cv::Mat toBgr(const Image& image) {
    cv::Mat bgr(image.height, image.width, CV_8UC3);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            bgr.at<cv::Vec3b>(y, x) = {p[2], p[1], p[0]};
        }
    return bgr;
}

/// A matrix header over the mask's bytes (no copy; the mask must outlive it).
inline cv::Mat view(const Mask& mask) {
    return cv::Mat(mask.height, mask.width, CV_8UC1, const_cast<std::uint8_t*>(mask.values.data()));
}

inline Mask toMask(const cv::Mat& m) {
    Mask out(m.cols, m.rows);
    cv::Mat header(m.rows, m.cols, CV_8UC1, out.values.data());
    m.copyTo(header);  // same size and type: copies into the mask's bytes
    return out;
}

inline std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

/// Throws InputError naming `what` when the mask's size differs from width x height, the size
/// of `against`.
inline void requireSize(const Mask& mask, int width, int height, const std::string& what,
                        const std::string& against = "image") {
    if (mask.width != width || mask.height != height)
        throw InputError("the " + what + " is " + sizeText(mask.width, mask.height) + " but the " +
                         against + " is " + sizeText(width, height));
}

}  // namespace tfs::selection_detail
