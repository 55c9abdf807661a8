#include "tfs/text/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <vector>

#include "tfs/core/error.h"

namespace tfs::text {

std::filesystem::path defaultFontPath() {
    if (const char* env = std::getenv("TFS_FONT"); env && *env) return env;
    static const char* const candidates[] = {
        "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
        "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
        "/usr/share/fonts/truetype/freefont/FreeSans.ttf",
    };
    std::string tried;
    for (const char* c : candidates) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(c, ec)) return c;
        tried += (tried.empty() ? "" : ", ") + std::string(c);
    }
    throw EnvironmentError("no font found (tried " + tried +
                           "; install fonts-dejavu-core or set TFS_FONT)");
}

namespace {

struct LibraryDeleter {
    void operator()(FT_Library l) const { FT_Done_FreeType(l); }
};
struct FaceDeleter {
    void operator()(FT_Face f) const { FT_Done_Face(f); }
};

struct Glyph {
    int left = 0, top = 0, width = 0, rows = 0, advance = 0;
    unsigned index = 0;
    std::vector<std::uint8_t> coverage;
};

// Decodes one code point; malformed sequences give '?' and consume one byte.
char32_t nextCodePoint(std::string_view s, std::size_t& i) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    int extra = b0 < 0x80 ? 0 : (b0 >> 5) == 6 ? 1 : (b0 >> 4) == 14 ? 2 : (b0 >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + extra >= s.size() + (extra == 0 ? 1 : 0)) {
        ++i;
        return U'?';
    }
    char32_t cp = extra == 0 ? b0 : (b0 & (0x3F >> extra));
    for (int k = 1; k <= extra; ++k) {
        const auto b = static_cast<unsigned char>(s[i + k]);
        if ((b >> 6) != 2) {
            ++i;
            return U'?';
        }
        cp = (cp << 6) | (b & 0x3F);
    }
    i += 1 + extra;
    return cp;
}

}  // namespace

struct Font::Impl {
    std::unique_ptr<FT_LibraryRec_, LibraryDeleter> library;
    std::unique_ptr<FT_FaceRec_, FaceDeleter> face;
    int pixelHeight = 16;
    int ascent = 0, descent = 0;
    mutable std::unordered_map<char32_t, Glyph> cache;

    const Glyph& glyph(char32_t cp) const {
        if (auto it = cache.find(cp); it != cache.end()) return it->second;
        Glyph g;
        g.index = FT_Get_Char_Index(face.get(), cp);
        if (g.index == 0 && cp != U'?') g.index = FT_Get_Char_Index(face.get(), U'?');
        if (FT_Load_Glyph(face.get(), g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_NORMAL) == 0) {
            const FT_GlyphSlot slot = face->glyph;
            const FT_Bitmap& bm = slot->bitmap;
            g.left = slot->bitmap_left;
            g.top = slot->bitmap_top;
            g.width = static_cast<int>(bm.width);
            g.rows = static_cast<int>(bm.rows);
            g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
            g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
            for (int y = 0; y < g.rows; ++y)
                std::copy_n(bm.buffer + static_cast<std::ptrdiff_t>(y) * bm.pitch, g.width,
                            g.coverage.begin() + static_cast<std::ptrdiff_t>(y) * g.width);
        }
        return cache.emplace(cp, std::move(g)).first->second;
    }

    int kerning(unsigned previous, unsigned current) const {
        if (!previous || !FT_HAS_KERNING(face.get())) return 0;
        FT_Vector k{};
        FT_Get_Kerning(face.get(), previous, current, FT_KERNING_DEFAULT, &k);
        return static_cast<int>((k.x + 32) >> 6);
    }

    // Calls f(glyph, penX) for each glyph of the string; returns the total advance.
    template <class F>
    int layout(std::string_view s, F&& f) const {
        int pen = 0;
        unsigned previous = 0;
        for (std::size_t i = 0; i < s.size();) {
            const Glyph& g = glyph(nextCodePoint(s, i));
            pen += kerning(previous, g.index);
            f(g, pen);
            pen += g.advance;
            previous = g.index;
        }
        return pen;
    }
};

Font::Font(int pixelHeight, const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
    if (pixelHeight < 4 || pixelHeight > 512)
        throw Error("font size " + std::to_string(pixelHeight) + " px is outside 4..512");
    FT_Library library = nullptr;
    if (FT_Init_FreeType(&library) != 0) throw Error("FreeType failed to initialise");
    impl_->library.reset(library);
    FT_Face face = nullptr;
    if (FT_New_Face(library, file.c_str(), 0, &face) != 0)
        throw EnvironmentError(file.string() + ": not a font FreeType can read (or missing)");
    impl_->face.reset(face);
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixelHeight)) != 0)
        throw Error(file.string() + ": cannot be scaled to " + std::to_string(pixelHeight) + " px");
    impl_->pixelHeight = pixelHeight;
    impl_->ascent = static_cast<int>((face->size->metrics.ascender + 63) >> 6);
    impl_->descent = static_cast<int>((-face->size->metrics.descender + 63) >> 6);
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

int Font::pixelHeight() const { return impl_->pixelHeight; }

TextExtent Font::measure(std::string_view utf8) const {
    TextExtent e;
    e.width = impl_->layout(utf8, [](const Glyph&, int) {});
    e.ascent = impl_->ascent;
    e.descent = impl_->descent;
    return e;
}

int Font::draw(Image& image, int x, int baselineY, std::string_view utf8,
               std::array<std::uint8_t, 3> rgb, Align align) const {
    const int width = measure(utf8).width;
    if (align == Align::Center) x -= width / 2;
    if (align == Align::Right) x -= width;
    impl_->layout(utf8, [&](const Glyph& g, int pen) {
        const int x0 = x + pen + g.left, y0 = baselineY - g.top;
        for (int gy = 0; gy < g.rows; ++gy) {
            const int y = y0 + gy;
            if (y < 0 || y >= image.height) continue;
            for (int gx = 0; gx < g.width; ++gx) {
                const int px = x0 + gx;
                if (px < 0 || px >= image.width) continue;
                const int a = g.coverage[static_cast<std::size_t>(gy) * g.width + gx];
                if (a == 0) continue;
                std::uint8_t* p = image.pixel(px, y);
                for (int c = 0; c < 3; ++c)
                    p[c] = static_cast<std::uint8_t>((rgb[c] * a + p[c] * (255 - a) + 127) / 255);
            }
        }
    });
    return width;
}

void Font::drawVertical(Image& image, int cx, int cy, std::string_view utf8,
                        std::array<std::uint8_t, 3> rgb) const {
    // Draw horizontally on a scratch image whose background is the destination's pixels read
    // through the rotation, then write it back rotated: keeps the anti-aliasing blend correct.
    const TextExtent e = measure(utf8);
    const int w = e.width, h = e.height();
    if (w <= 0 || h <= 0) return;
    const int left = cx - h / 2, top = cy - w / 2;
    // Scratch (sx, sy) lands on the destination at (left + sy, top + w - 1 - sx).
    Image scratch(w, h);
    auto inside = [&](int dx, int dy) {
        return dx >= 0 && dy >= 0 && dx < image.width && dy < image.height;
    };
    for (int sy = 0; sy < h; ++sy)
        for (int sx = 0; sx < w; ++sx) {
            const int dx = left + sy, dy = top + w - 1 - sx;
            if (inside(dx, dy)) std::copy_n(image.pixel(dx, dy), 3, scratch.pixel(sx, sy));
        }
    draw(scratch, 0, e.ascent, utf8, rgb);
    for (int sy = 0; sy < h; ++sy)
        for (int sx = 0; sx < w; ++sx) {
            const int dx = left + sy, dy = top + w - 1 - sx;
            if (inside(dx, dy)) std::copy_n(scratch.pixel(sx, sy), 3, image.pixel(dx, dy));
        }
}

}  // namespace tfs::text
