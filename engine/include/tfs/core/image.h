#pragma once
// An 8-bit RGB image, row 0 at the top: what the renderer makes and the similarity metrics read.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace tfs {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes, row-major, top row first

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
    [[nodiscard]] bool empty() const { return width == 0 || height == 0; }
    [[nodiscard]] std::uint8_t* pixel(int x, int y) {
        return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
    }
    [[nodiscard]] const std::uint8_t* pixel(int x, int y) const {
        return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
    }
};

/// An 8-bit single-channel mask, same layout as Image; non-zero = selected.
struct Mask {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> values;

    Mask() = default;
    Mask(int w, int h, std::uint8_t fill = 0)
        : width(w), height(h), values(static_cast<std::size_t>(w) * h, fill) {}
    [[nodiscard]] bool empty() const { return width == 0 || height == 0; }
    [[nodiscard]] std::size_t count() const;  ///< number of selected pixels
};

/// Writes a PNG atomically (temporary file in the same folder, then rename).
/// Throws InputError naming the path when the folder is missing or not writable.
void writePng(const std::filesystem::path& path, const Image& image);
void writePng(const std::filesystem::path& path, const Mask& mask);
/// Reads a PNG (grey images become RGB). Throws InputError when missing or not a readable image.
Image readPng(const std::filesystem::path& path);
/// Reads a PNG as a mask: any channel > 127 counts as selected. Throws InputError.
Mask readMaskPng(const std::filesystem::path& path);

/// Mean absolute difference per channel (0..255) and the largest difference; sizes must match
/// (throws Error otherwise).
struct ImageDifference {
    double meanAbs = 0.0;
    int maxAbs = 0;
};
ImageDifference compareImages(const Image& a, const Image& b);

/// The images side by side, top-aligned, `gap` pixels of `background` (0..255) between them.
Image sideBySide(const std::vector<const Image*>& images, int gap = 4,
                 std::uint8_t background = 255);

}  // namespace tfs
