#pragma once
// Text drawn into our RGB images with FreeType: plot axis labels, video captions. The public
// header exposes no FreeType type.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string_view>

#include "tfs/core/image.h"

namespace tfs::text {

/// A system sans-serif font: $TFS_FONT when set, else the first of DejaVu Sans, Liberation Sans
/// and FreeSans found under /usr/share/fonts. Throws Error naming the places searched when none
/// is there (package fonts-dejavu-core).
std::filesystem::path defaultFontPath();

struct TextExtent {
    int width = 0;    ///< advance of the whole string, pixels
    int ascent = 0;   ///< pixels above the baseline (the font's, not the string's)
    int descent = 0;  ///< pixels below the baseline
    [[nodiscard]] int height() const { return ascent + descent; }
};

enum class Align { Left, Center, Right };

/// One face at one pixel size. Not thread-safe (FreeType faces are not): one Font per thread.
class Font {
  public:
    /// Throws Error when the file is missing or not a font FreeType reads.
    explicit Font(int pixelHeight = 16, const std::filesystem::path& file = defaultFontPath());
    ~Font();
    Font(Font&&) noexcept;
    Font& operator=(Font&&) noexcept;

    [[nodiscard]] int pixelHeight() const;
    /// UTF-8 text; invalid bytes are drawn as '?'.
    [[nodiscard]] TextExtent measure(std::string_view utf8) const;
    /// Draws anti-aliased text with its baseline at `baselineY`; `x` is the left, centre or right
    /// edge per `align`. Clipped to the image. Returns the drawn width.
    int draw(Image& image, int x, int baselineY, std::string_view utf8,
             std::array<std::uint8_t, 3> rgb, Align align = Align::Left) const;
    /// Draws text rotated 90 degrees counter-clockwise (reads bottom to top, for a y-axis
    /// label), centred on (cx, cy).
    void drawVertical(Image& image, int cx, int cy, std::string_view utf8,
                      std::array<std::uint8_t, 3> rgb) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace tfs::text
