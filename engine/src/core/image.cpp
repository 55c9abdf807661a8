#include "tfs/core/image.h"

#include <png.h>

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

// Read through libpng's simplified API rather than OpenCV: it keeps libpng's errors and
// warnings in the png_image (OpenCV lets them print "libpng error: ..." lines on stderr before
// our one-line message). Alpha is dropped, not composited, as OpenCV's IMREAD_COLOR did.
struct DecodedPng {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};

DecodedPng decode(const std::filesystem::path& path) {
    const std::string bytes = readFile(path);
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    struct Guard {
        png_image* png;
        ~Guard() { png_image_free(png); }
    } guard{&png};
    const auto problem = [&](const char* what) {
        const std::string detail = png.message[0] != '\0' ? png.message : "";
        return InputError(path.string(),
                          std::string(what) + (detail.empty() ? "" : " (" + detail + ")"));
    };
    if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
        throw problem("not a readable PNG image");
    // The same bound as every image the product makes: a header cannot make us allocate more.
    if (png.width < 1 || png.height < 1 || png.width > 16384 || png.height > 16384)
        throw InputError(path.string(), "PNG of " + std::to_string(png.width) + "x" +
                                            std::to_string(png.height) +
                                            " pixels is outside 1..16384 on a side");
    png.format = PNG_FORMAT_RGBA;
    DecodedPng out;
    out.width = static_cast<int>(png.width);
    out.height = static_cast<int>(png.height);
    out.rgba.resize(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, out.rgba.data(), 0, nullptr))
        throw problem("corrupt PNG image");
    return out;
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
    const DecodedPng png = decode(path);
    Image image(png.width, png.height);
    const std::size_t n = static_cast<std::size_t>(png.width) * png.height;
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) image.rgb[3 * i + c] = png.rgba[4 * i + c];
    return image;
}

Mask readMaskPng(const std::filesystem::path& path) {
    const DecodedPng png = decode(path);
    Mask mask(png.width, png.height);
    for (std::size_t i = 0; i < mask.values.size(); ++i) {
        const std::uint8_t* p = &png.rgba[4 * i];
        mask.values[i] = (p[0] > 127 || p[1] > 127 || p[2] > 127) ? 255 : 0;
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
