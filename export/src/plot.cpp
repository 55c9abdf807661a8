#include "tfs/export/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tfs/text/font.h"

namespace tfs::video {

using Rgb8 = std::array<std::uint8_t, 3>;

std::vector<double> niceTicks(double lo, double hi, int count) {
    std::vector<double> ticks;
    if (!(hi > lo) || count < 1) return {lo};
    const double raw = (hi - lo) / count;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw) {
            step = m * magnitude;
            break;
        }
    const double first = std::ceil(lo / step - 1e-9) * step;
    for (double t = first; t <= hi + step * 1e-9; t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    return ticks;
}

namespace {

std::string tickText(double v, double step) {
    const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

class Canvas {
  public:
    explicit Canvas(Image& img) : img_(img) {}
    void put(int x, int y, const Rgb8& c) {
        if (x < 0 || y < 0 || x >= img_.width || y >= img_.height) return;
        std::uint8_t* p = img_.pixel(x, y);
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
    }
    void hline(int x0, int x1, int y, const Rgb8& c) {
        for (int x = x0; x <= x1; ++x) put(x, y, c);
    }
    void vline(int x, int y0, int y1, const Rgb8& c) {
        for (int y = y0; y <= y1; ++y) put(x, y, c);
    }
    /// A 2 px line; dashed lines skip every other 5 px.
    void line(double x0, double y0, double x1, double y1, const Rgb8& c, bool dashed) {
        const int steps = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
        for (int k = 0; k <= steps; ++k) {
            if (dashed && (k / 5) % 2 == 1) continue;
            const double t = static_cast<double>(k) / steps;
            const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
            const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
            put(x, y, c);
            put(x, y + 1, c);
            put(x + 1, y, c);
        }
    }
    void marker(double x, double y, const Rgb8& c) {
        const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) put(cx + dx, cy + dy, c);
    }

  private:
    Image& img_;
};

}  // namespace

Image plot(const std::vector<PlotSeries>& series, const PlotAxes& axes, int width, int height) {
    Image img(width, height);
    std::fill(img.rgb.begin(), img.rgb.end(), 255);
    Canvas canvas(img);
    const text::Font small(12), label(14);
    const Rgb8 black{0, 0, 0}, grey{90, 90, 90}, grid{225, 225, 225};

    bool legend = false;
    int legendWidth = 0;
    for (const PlotSeries& s : series)
        if (!s.label.empty()) {
            legend = true;
            legendWidth = std::max(legendWidth, small.measure(s.label).width);
        }
    const int left = 58, top = axes.title.empty() ? 14 : 34, bottom = 46;
    const int right = legend ? legendWidth + 52 : 16;
    const int x0 = left, x1 = width - right, y0 = top, y1 = height - bottom;  // plot area
    if (x1 - x0 < 20 || y1 - y0 < 20) return img;

    std::size_t n = 0;
    for (const auto& s : series) n = std::max(n, s.values.size());
    const double yMin = axes.yMin, yMax = axes.yMax > axes.yMin ? axes.yMax : axes.yMin + 1;
    const double xMin = axes.xStart, xMax = axes.xStart + (n > 1 ? n - 1.0 : 1.0);
    auto px = [&](double x) { return x0 + (x - xMin) / (xMax - xMin) * (x1 - x0); };
    auto py = [&](double v) {
        return y1 - (std::clamp(v, yMin, yMax) - yMin) / (yMax - yMin) * (y1 - y0);
    };

    // Grid and ticks.
    const auto yTicks = niceTicks(yMin, yMax, 5);
    const double yStep = yTicks.size() > 1 ? yTicks[1] - yTicks[0] : 1.0;
    for (double t : yTicks) {
        const int y = static_cast<int>(std::lround(py(t)));
        canvas.hline(x0 + 1, x1, y, grid);
        canvas.hline(x0 - 4, x0, y, black);
        small.draw(img, x0 - 7, y + 4, tickText(t, yStep), grey, text::Align::Right);
    }
    auto xTicks = niceTicks(xMin, xMax, std::min(10, std::max(1, static_cast<int>(xMax - xMin))));
    const double xStep = std::max(1.0, xTicks.size() > 1 ? xTicks[1] - xTicks[0] : 1.0);
    for (double t : xTicks) {
        if (std::abs(t - std::round(t)) > 1e-9) continue;  // frames are integers
        const int x = static_cast<int>(std::lround(px(t)));
        canvas.vline(x, y0, y1 - 1, grid);
        canvas.vline(x, y1, y1 + 4, black);
        small.draw(img, x, y1 + 18, tickText(t, xStep), grey, text::Align::Center);
    }
    canvas.hline(x0, x1, y1, black);
    canvas.vline(x0, y0, y1, black);
    if (!axes.xLabel.empty())
        label.draw(img, (x0 + x1) / 2, height - 8, axes.xLabel, black, text::Align::Center);
    if (!axes.yLabel.empty()) label.drawVertical(img, 12, (y0 + y1) / 2, axes.yLabel, black);
    if (!axes.title.empty())
        label.draw(img, (x0 + x1) / 2, 22, axes.title, black, text::Align::Center);

    // Dashed series first, so the measured curves lie on top of their targets.
    for (int pass = 0; pass < 2; ++pass)
        for (const PlotSeries& s : series) {
            if (s.dashed != (pass == 0)) continue;
            for (std::size_t i = 0; i < s.values.size(); ++i) {
                const double x = px(xMin + i), y = py(s.values[i]);
                if (i + 1 < s.values.size())
                    canvas.line(x, y, px(xMin + i + 1), py(s.values[i + 1]), s.rgb, s.dashed);
                if (!s.dashed) canvas.marker(x, y, s.rgb);
            }
        }

    if (legend) {
        int y = y0 + 10;
        for (const PlotSeries& s : series) {
            if (s.label.empty()) continue;
            const int lx = x1 + 12;
            canvas.line(lx, y - 4, lx + 22, y - 4, s.rgb, s.dashed);
            if (!s.dashed) canvas.marker(lx + 11, y - 4, s.rgb);
            small.draw(img, lx + 28, y, s.label, black);
            y += 20;
        }
    }
    return img;
}

}  // namespace tfs::video
