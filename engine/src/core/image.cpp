#include "tfs/core/image.h"

#include <algorithm>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"

namespace tfs {
namespace {

void writeEncoded(const std::filesystem::path& path, const cv::Mat& mat) {
    std::vector<uchar> bytes;
    try {
        if (!cv::imencode(".png", mat, bytes))
            throw InputError(path.string(), "PNG encoding failed");
    } catch (const cv::Exception& e) {
        throw InputError(path.string(), std::string("PNG encoding failed: ") + e.err);
    }
    writeFileAtomic(path,
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

cv::Mat decode(const std::filesystem::path& path) {
    const std::string bytes = readFile(path);
    cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
    cv::Mat mat;
    try {
        mat = cv::imdecode(raw, cv::IMREAD_COLOR);
    } catch (const cv::Exception&) {
        mat.release();
    }
    if (mat.empty()) throw InputError(path.string(), "not a readable PNG image");
    return mat;
}

}  // namespace

std::size_t Mask::count() const {
    return static_cast<std::size_t>(
        std::count_if(values.begin(), values.end(), [](std::uint8_t v) { return v != 0; }));
}

void writePng(const std::filesystem::path& path, const Image& image) {
    if (image.empty()) throw InputError(path.string(), "cannot write an empty image");
    cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    writeEncoded(path, bgr);
}

void writePng(const std::filesystem::path& path, const Mask& mask) {
    if (mask.empty()) throw InputError(path.string(), "cannot write an empty mask");
    cv::Mat m(mask.height, mask.width, CV_8UC1, const_cast<std::uint8_t*>(mask.values.data()));
    cv::Mat out = m.clone();
    out.setTo(255, m != 0);
    writeEncoded(path, out);
}

Image readPng(const std::filesystem::path& path) {
    cv::Mat bgr = decode(path);
    Image image(bgr.cols, bgr.rows);
    cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, image.rgb.data());
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return image;
}

Mask readMaskPng(const std::filesystem::path& path) {
    cv::Mat bgr = decode(path);
    Mask mask(bgr.cols, bgr.rows);
    for (int y = 0; y < bgr.rows; ++y) {
        const auto* row = bgr.ptr<cv::Vec3b>(y);
        for (int x = 0; x < bgr.cols; ++x) {
            const auto& p = row[x];
            mask.values[static_cast<std::size_t>(y) * bgr.cols + x] =
                (p[0] > 127 || p[1] > 127 || p[2] > 127) ? 255 : 0;
        }
    }
    return mask;
}

ImageDifference compareImages(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw Error("cannot compare images of different sizes");
    ImageDifference d;
    long long sum = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        const int diff = std::abs(int(a.rgb[i]) - int(b.rgb[i]));
        sum += diff;
        d.maxAbs = std::max(d.maxAbs, diff);
    }
    d.meanAbs = a.rgb.empty() ? 0.0 : double(sum) / double(a.rgb.size());
    return d;
}

Image sideBySide(const std::vector<const Image*>& images, int gap, std::uint8_t background) {
    int width = 0, height = 0;
    for (const Image* im : images) {
        width += im->width + (width > 0 ? gap : 0);
        height = std::max(height, im->height);
    }
    Image out(width, height);
    std::fill(out.rgb.begin(), out.rgb.end(), background);
    int x0 = 0;
    for (const Image* im : images) {
        for (int y = 0; y < im->height; ++y)
            std::copy_n(im->pixel(0, y), std::size_t(im->width) * 3, out.pixel(x0, y));
        x0 += im->width + gap;
    }
    return out;
}

}  // namespace tfs
