// `tfstudio-cli select rect|ellipse|lazy|scissors IMAGE.png ... -o MASK.png`: selection masks
// from the engine's tools, and `select bench` to time the interactive ones.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_common.h"
#include "tfs/core/error.h"
#include "tfs/selection/intelligent_scissors.h"
#include "tfs/selection/lazy_snapping.h"
#include "tfs/selection/masks.h"
#include "tfs/selection/overlay.h"

namespace tfs::cli {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

/// Whole numbers separated by `sep`, exactly `count` of them (0 = any number).
std::vector<int> parseInts(const std::string& text, char sep, std::size_t count,
                           const std::string& flag) {
    std::vector<int> out;
    std::stringstream ss(text);
    for (std::string part; std::getline(ss, part, sep);) {
        std::size_t used = 0;
        int v = 0;
        try {
            v = std::stoi(part, &used);
        } catch (const std::exception&) {
            used = std::string::npos;
        }
        if (used != part.size()) throw InputError(flag + ": '" + part + "' is not a whole number");
        out.push_back(v);
    }
    if (count && out.size() != count)
        throw InputError(flag + ": expected " + std::to_string(count) + " numbers, got '" + text +
                         "'");
    return out;
}

/// "x,y;x,y;..." -> points.
std::vector<PixelPoint> parsePoints(const std::string& text, const std::string& flag) {
    std::vector<PixelPoint> points;
    std::stringstream ss(text);
    for (std::string pair; std::getline(ss, pair, ';');) {
        if (pair.empty()) continue;
        const auto xy = parseInts(pair, ',', 2, flag);
        points.push_back({xy[0], xy[1]});
    }
    return points;
}

PixelRect parseRect(const std::string& text) {
    const auto v = parseInts(text, ',', 4, "--rect");
    return {v[0], v[1], v[2], v[3]};
}

/// Options every tool shares: the output mask, its post-processing, an overlay image.
struct Output {
    std::string mask, overlay, add, subtract, intersect, size;
    int feather = 0;
    bool invert = false, json = false;

    void add_to(CLI::App& sub) {
        sub.add_option("-o,--output", mask, "Output mask PNG (white = selected)")->required();
        sub.add_option("--overlay", overlay, "Also write the image with the selection tinted");
        sub.add_option("--add", add, "Union with this mask PNG");
        sub.add_option("--subtract", subtract, "Remove this mask PNG's pixels");
        sub.add_option("--intersect", intersect, "Keep only pixels also in this mask PNG");
        sub.add_flag("--invert", invert, "Select the complement (after --add/--subtract/...)");
        sub.add_option("--feather", feather,
                       "Soften the edge by N px (grey levels; readers threshold at 128)");
        sub.add_option("--size", size, "Scale the mask to N or WxH (nearest) before writing");
        sub.add_flag("--json", json, "Machine-readable summary");
    }

    /// Applies the post-processing, writes the files and prints a summary. The overlay shows the
    /// selection tinted with `marks` (strokes, clicks) painted on top, as the paper's figures do.
    void write(const Image& image, Mask m, const std::vector<std::pair<Mask, Rgb8>>& marks,
               nlohmann::json info) const {
        const auto combine = [&](const std::string& path, MaskOp op, const char* flag) {
            if (path.empty()) return;
            const Mask other = readMaskPng(path);
            if (other.width != m.width || other.height != m.height)
                throw InputError(path, std::string(flag) + " mask is " +
                                           sizeText(other.width, other.height) +
                                           ", the selection is " + sizeText(m.width, m.height));
            m = combineMasks(m, other, op);
        };
        combine(add, MaskOp::Add, "--add");
        combine(subtract, MaskOp::Subtract, "--subtract");
        combine(intersect, MaskOp::Intersect, "--intersect");
        if (invert) m = invertMask(m);
        if (feather < 0) throw InputError("--feather must be 0 or more pixels");
        if (m.count() == 0) throw InputError(mask, "the selection is empty; nothing written");
        if (!overlay.empty()) {
            Image shown = maskOverlay(image, m);
            for (const auto& [marked, colour] : marks) shown = paintMask(shown, marked, colour);
            writePng(overlay, shown);
        }
        if (!size.empty()) {
            const auto [w, h] = parseSize(size);
            m = resizeMask(m, w, h);
        }
        info["selected_pixels"] = m.count();
        info["size"] = {m.width, m.height};
        if (feather > 0) {
            m = featherMask(m, feather);
            saveMask(mask, m);
        } else {
            writePng(mask, m);
        }
        if (json) {
            info["output"] = mask;
            std::printf("%s\n", info.dump(2).c_str());
        } else {
            std::printf("wrote %s (%s, %zu pixels selected)\n", mask.c_str(),
                        sizeText(m.width, m.height).c_str(), info["selected_pixels"].get<size_t>());
        }
    }
};

struct ShapeArgs {
    std::string image, rect;
    Output out;
};

void addShape(CLI::App& parent, const std::string& name, bool ellipse) {
    auto a = std::make_shared<ShapeArgs>();
    CLI::App* sub = parent.add_subcommand(
        name, ellipse ? "Select the ellipse inscribed in a rectangle" : "Select a rectangle");
    sub->add_option("image", a->image, "The image the selection is made on (PNG)")->required();
    sub->add_option("--rect", a->rect, "x,y,w,h in pixels, top-left origin")->required();
    a->out.add_to(*sub);
    sub->callback([a, ellipse] {
        const Image image = readPng(a->image);
        const PixelRect r = parseRect(a->rect);
        Mask m;
        flagged("--rect", [&] {
            m = ellipse ? ellipseMask(image.width, image.height, r)
                        : rectangleMask(image.width, image.height, r);
        });
        a->out.write(image, m, {}, {{"tool", ellipse ? "ellipse" : "rect"}});
    });
}

struct LazyArgs {
    std::string image, fg, bg;
    std::vector<std::string> fgStrokes, bgStrokes;
    int brush = 3;
    Output out;
};

/// The strokes of one side: a stroke-mask PNG and/or polylines drawn with the brush.
Mask strokes(const Image& image, const std::string& png, const std::vector<std::string>& paths,
             int brush, const std::string& flag) {
    Mask m(image.width, image.height);
    if (!png.empty()) {
        const Mask painted = readMaskPng(png);
        if (painted.width != image.width || painted.height != image.height)
            throw InputError(png, "stroke mask is " + sizeText(painted.width, painted.height) +
                                      ", the image is " + sizeText(image.width, image.height));
        m = painted;
    }
    for (const auto& path : paths) {
        const auto points = parsePoints(path, flag + "-stroke");
        flagged(flag + "-stroke", [&] {
            m = combineMasks(m, strokeMask(image.width, image.height, points, brush), MaskOp::Add);
        });
    }
    return m;
}

void addLazy(CLI::App& parent) {
    auto a = std::make_shared<LazyArgs>();
    CLI::App* sub =
        parent.add_subcommand("lazy", "Lazy snapping from foreground/background strokes");
    sub->add_option("image", a->image, "The image the selection is made on (PNG)")->required();
    sub->add_option("--fg", a->fg,
                    "Foreground strokes: a PNG of the image's size, white = painted");
    sub->add_option("--bg", a->bg, "Background strokes: a PNG of the image's size");
    sub->add_option("--fg-stroke", a->fgStrokes,
                    "A foreground polyline \"x,y;x,y;...\" (repeatable)")
        ->allow_extra_args(false);  // one polyline per flag: never swallow the image
    sub->add_option("--bg-stroke", a->bgStrokes, "A background polyline (repeatable)")
        ->allow_extra_args(false);
    sub->add_option("--brush", a->brush, "Brush radius in pixels for --fg-stroke/--bg-stroke (3)");
    a->out.add_to(*sub);
    sub->callback([a] {
        const Image image = readPng(a->image);
        const Mask fg = strokes(image, a->fg, a->fgStrokes, a->brush, "--fg");
        const Mask bg = strokes(image, a->bg, a->bgStrokes, a->brush, "--bg");
        if (fg.count() == 0)
            throw InputError("no foreground strokes: give --fg or --fg-stroke inside the feature");
        if (bg.count() == 0)
            throw InputError("no background strokes: give --bg or --bg-stroke outside the feature");
        const auto start = Clock::now();
        const Mask m = lazySnap(image, fg, bg);
        const double ms = msSince(start);
        a->out.write(image, m, {{fg, kForegroundStroke}, {bg, kBackgroundStroke}},
                     {{"tool", "lazy"}, {"milliseconds", ms}});
    });
}

struct ScissorsArgs {
    std::string image, points;
    Output out;
};

void addScissors(CLI::App& parent) {
    auto a = std::make_shared<ScissorsArgs>();
    CLI::App* sub = parent.add_subcommand(
        "scissors", "Intelligent scissors: clicks along the outline, closed and filled");
    sub->add_option("image", a->image, "The image the selection is made on (PNG)")->required();
    sub->add_option("--points", a->points, "Clicks \"x,y;x,y;...\" along the outline, in order")
        ->required();
    a->out.add_to(*sub);
    sub->callback([a] {
        const Image image = readPng(a->image);
        const auto points = parsePoints(a->points, "--points");
        const auto start = Clock::now();
        Mask m;
        flagged("--points", [&] { m = scissorsMask(image, points); });
        const double ms = msSince(start);
        Mask dots(image.width, image.height);
        for (const auto& p : points)
            dots = combineMasks(dots, strokeMask(image.width, image.height, {p}, 2), MaskOp::Add);
        a->out.write(image, m, {{dots, kForegroundStroke}},
                     {{"tool", "scissors"}, {"milliseconds", ms}, {"points", points.size()}});
    });
}

struct BenchArgs {
    int size = 512, refinements = 10, moves = 50;
    bool json = false;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

/// Times the interactive tools on a textured disk (the tests' scene) at size x size: lazy
/// snapping's first cut and its refinements (one stroke added each), the scissors' set-up, clicks
/// and mouse moves.
void runBench(const BenchArgs& a) {
    if (a.size < 64 || a.size > 4096) throw InputError("--size must lie in 64..4096");
    if (a.refinements < 1 || a.moves < 1)
        throw InputError("--refinements and --moves must be >= 1");
    const int n = a.size, cx = n / 2, cy = n / 2 + n / 32, r = 3 * n / 10;
    Image image(n, n);
    Mask truth(n, n);
    std::uint32_t state = 12345;  // a fixed LCG: the same noise every run
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const bool in = (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r;
            truth.values[std::size_t(y) * n + x] = in ? 255 : 0;
            const int base[2][3] = {{40, 50, 90}, {200, 120, 60}};
            for (int c = 0; c < 3; ++c) {
                state = state * 1664525u + 1013904223u;
                const int v = base[in][c] + int(state >> 24) % 61 - 30;
                image.pixel(x, y)[c] = std::uint8_t(std::clamp(v, 0, 255));
            }
        }
    const auto at = [&](double angle, double radius) {
        return PixelPoint{int(cx + radius * std::cos(angle)), int(cy + radius * std::sin(angle))};
    };
    const int brush = std::max(1, n / 128);
    Mask fg = strokeMask(n, n, {at(3.0, 0.6 * r), at(0.2, 0.5 * r)}, brush);
    Mask bg = strokeMask(n, n, {{n / 20, n / 20}, {n - n / 20, n / 20}}, brush);
    auto start = Clock::now();
    LazySnapping lazy(image);
    const double lazySetup = msSince(start);
    start = Clock::now();
    lazy.update(fg, bg);
    const double lazyFirst = msSince(start);
    std::vector<double> refine;
    for (int i = 0; i < a.refinements; ++i) {
        const double angle = 2.4 * i;  // spread around the disk
        const bool inside = i % 2 == 0;
        const double rad = inside ? 0.7 * r : 1.3 * r;
        const Mask stroke = strokeMask(n, n, {at(angle, rad), at(angle + 0.2, rad)}, brush);
        start = Clock::now();
        lazy.update(inside ? stroke : Mask(), inside ? Mask() : stroke);
        refine.push_back(msSince(start));
    }
    const double lazyIoU = maskIoU(lazy.mask(), truth);

    start = Clock::now();
    IntelligentScissors scissors(image);
    const double setup = msSince(start);
    std::vector<double> clicks, moves;
    const int count = 6;
    for (int i = 0; i < count; ++i) {
        const double angle = 2 * 3.14159265358979 * i / count;
        start = Clock::now();
        scissors.addPoint(at(angle, r));
        clicks.push_back(msSince(start));
        for (int m = 1; m <= a.moves; ++m) {  // the mouse travels to the next click
            const PixelPoint p = at(angle + 2 * 3.14159265358979 / count * m / a.moves, r);
            start = Clock::now();
            (void)scissors.previewTo(p);
            moves.push_back(msSince(start));
        }
    }
    start = Clock::now();
    const Mask closed = scissors.closedMask();
    const double close = msSince(start);
    const double scissorsIoU = maskIoU(closed, truth);
    const nlohmann::json j{{"size", n},
                           {"lazy",
                            {{"setup_ms", lazySetup},
                             {"first_update_ms", lazyFirst},
                             {"refinement_median_ms", median(refine)},
                             {"refinement_max_ms", *std::max_element(refine.begin(), refine.end())},
                             {"refinements", a.refinements},
                             {"iou", lazyIoU}}},
                           {"scissors",
                            {{"setup_ms", setup},
                             {"click_median_ms", median(clicks)},
                             {"move_median_ms", median(moves)},
                             {"move_max_ms", *std::max_element(moves.begin(), moves.end())},
                             {"close_ms", close},
                             {"iou", scissorsIoU}}}};
    if (a.json) {
        std::printf("%s\n", j.dump(2).c_str());
        return;
    }
    std::printf(
        "%dx%d\nlazy snapping: set-up %.1f ms, first update %.1f ms, refinement median %.1f ms "
        "(max %.1f, %d updates), IoU %.3f\n",
        n, n, lazySetup, lazyFirst, median(refine), j["lazy"]["refinement_max_ms"].get<double>(),
        a.refinements, lazyIoU);
    std::printf(
        "scissors: set-up %.1f ms, click median %.1f ms, move median %.3f ms (max %.3f), "
        "close %.1f ms, IoU %.3f\n",
        setup, median(clicks), median(moves), j["scissors"]["move_max_ms"].get<double>(), close,
        scissorsIoU);
}

void addBench(CLI::App& parent) {
    auto a = std::make_shared<BenchArgs>();
    CLI::App* sub =
        parent.add_subcommand("bench", "Time lazy snapping and the scissors on a synthetic image");
    sub->add_option("--size", a->size, "Image size in pixels (default 512)");
    sub->add_option("--refinements", a->refinements, "Lazy-snapping updates to time (10)");
    sub->add_option("--moves", a->moves, "Mouse moves timed between scissors clicks (50)");
    sub->add_flag("--json", a->json, "Machine-readable output");
    sub->callback([a] { runBench(*a); });
}

}  // namespace

void addSelectCommand(CLI::App& app) {
    CLI::App* sub = app.add_subcommand("select", "Make a selection mask on an image");
    sub->require_subcommand(1);
    addShape(*sub, "rect", false);
    addShape(*sub, "ellipse", true);
    addLazy(*sub);
    addScissors(*sub);
    addBench(*sub);
}

}  // namespace tfs::cli
