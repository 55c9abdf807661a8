#include "tfs/tf/lut.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "tf_internal.h"
#include "tfs/core/error.h"

namespace tfs {

namespace {

constexpr long long kMaxEntries = 1LL << 26;

void checkDomain(const LutDomain& d) {
    auto bad = [](const std::string& problem) { throw InputError("LUT domain", problem); };
    if (d.valueBins < 1 || d.gradientBins < 1)
        bad("needs valueBins >= 1 and gradientBins >= 1, got " + std::to_string(d.valueBins) +
            " x " + std::to_string(d.gradientBins));
    if (static_cast<long long>(d.valueBins) * d.gradientBins > kMaxEntries)
        bad("more than 2^26 entries requested");
    if (!std::isfinite(d.valueMin) || !std::isfinite(d.valueMax) || d.valueMax < d.valueMin)
        bad("value range must be finite with valueMax >= valueMin");
    if (d.gradientBins > 1 && !(std::isfinite(d.gradientMax) && d.gradientMax > 0.0f))
        bad("gradientMax must be finite and > 0 when gradientBins > 1");
}

// binValue divides by valueBins - 1; a one-bin domain samples valueMin.
double sampleValue(const LutDomain& d, int bin) {
    return d.valueBins == 1 ? double(d.valueMin) : d.binValue(bin);
}

// Walks the sorted points once along the (monotonic) bin values instead of searching per bin;
// `end` tracks upper_bound, matching colorAt/opacityAt's choice of segment exactly.
void fillRow1D(const TransferFunction1D& tf, const LutDomain& d, std::array<float, 4>* row) {
    const auto& cp = tf.color;
    const auto& op = tf.opacity;
    std::size_t ce = 0;
    std::size_t oe = 0;
    for (int v = 0; v < d.valueBins; ++v) {
        const double x = sampleValue(d, v);
        std::array<float, 4>& out = row[v];
        while (ce < cp.size() && cp[ce].x <= x) ++ce;
        if (cp.empty()) {
            out[0] = out[1] = out[2] = 0.0f;
        } else if (ce == 0 || ce == cp.size()) {
            const Rgb& c = (ce == 0 ? cp.front() : cp.back()).rgb;
            out[0] = c[0], out[1] = c[1], out[2] = c[2];
        } else {
            const ColorPoint& a = cp[ce - 1];
            const ColorPoint& b = cp[ce];
            const double t = detail::segmentParameter(a.x, b.x, x);
            for (int c = 0; c < 3; ++c)
                out[c] = static_cast<float>(detail::lerp(a.rgb[c], b.rgb[c], t));
        }
        while (oe < op.size() && op[oe].x <= x) ++oe;
        double alpha = 0.0;
        if (op.empty()) {
            alpha = 0.0;
        } else if (oe == 0 || oe == op.size()) {
            alpha = (oe == 0 ? op.front() : op.back()).alpha;
        } else {
            const OpacityPoint& a = op[oe - 1];
            const OpacityPoint& b = op[oe];
            alpha = detail::lerp(a.alpha, b.alpha, detail::segmentParameter(a.x, b.x, x));
        }
        out[3] = static_cast<float>(alpha);
    }
}

void build1D(const TransferFunction1D& tf, const LutDomain& d, Lut& out) {
    fillRow1D(tf, d, out.rgba.data());
    const auto row = out.rgba.begin();
    for (int g = 1; g < d.gradientBins; ++g)
        std::copy(row, row + d.valueBins, row + static_cast<std::ptrdiff_t>(g) * d.valueBins);
}

// Running sums per value bin of one gradient row, combined in the same order and with the same
// arithmetic as TransferFunction2D::rgbaAt.
struct Accum {
    double transparency;
    double weight;
    double sum[3];
};

// One widget's cut through a gradient row: the bins [lo, hi] it may cover.
struct Span {
    const TriangleWidget* w;
    double halfWidth;
    int lo;
    int hi;
};

// The widget's bins on the row at gradient gv, with a bin of slack each side against rounding
// (the per-bin test decides the exact edge). False when the widget misses the row.
bool spanOnRow(const TriangleWidget& w, double gv, const LutDomain& d, double scale, Span& out) {
    if (!(gv >= 0.0 && gv <= w.height) || !(w.maxOpacity > 0.0)) return false;
    // The same expression as TriangleWidget::opacityAt, so edges fall on the same bins.
    out = {&w, 0.5 * w.baseWidth + 0.5 * (w.width - w.baseWidth) * (gv / w.height), 0,
           d.valueBins - 1};
    if (scale <= 0.0) return true;
    const double reach = std::max(out.halfWidth, 0.0);
    const double blo = std::floor((w.value - reach - d.valueMin) * scale) - 1.0;
    const double bhi = std::ceil((w.value + reach - d.valueMin) * scale) + 1.0;
    if (!(bhi >= 0.0 && blo <= out.hi)) return false;
    out.lo = static_cast<int>(std::max(blo, 0.0));
    out.hi = static_cast<int>(std::min(bhi, double(out.hi)));
    return true;
}

// Widgets are visited over their bounding span on each row only. The opacity formula is
// TriangleWidget::opacityAt inlined (a call per bin would dominate the build time).
void build2D(const TransferFunction2D& tf, const LutDomain& d, Lut& out) {
    const int n = d.valueBins;
    std::vector<double> xs(static_cast<std::size_t>(n));
    for (int v = 0; v < n; ++v) xs[v] = sampleValue(d, v);
    std::vector<Accum> acc(static_cast<std::size_t>(n));
    std::vector<Span> spans;
    spans.reserve(tf.widgets.size());
    const double range = double(d.valueMax) - double(d.valueMin);
    const double scale = range > 0.0 ? (n - 1) / range : 0.0;
    for (int g = 0; g < d.gradientBins; ++g) {
        const double gv = d.binGradient(g);
        std::array<float, 4>* row = out.rgba.data() + static_cast<std::ptrdiff_t>(g) * n;
        spans.clear();
        int rowLo = n;
        int rowHi = -1;
        for (const TriangleWidget& w : tf.widgets) {
            Span s;
            if (!spanOnRow(w, gv, d, scale, s)) continue;
            spans.push_back(s);
            rowLo = std::min(rowLo, s.lo);
            rowHi = std::max(rowHi, s.hi);
        }
        constexpr std::array<float, 4> kClear{0.0f, 0.0f, 0.0f, 0.0f};
        if (spans.empty()) {
            std::fill(row, row + n, kClear);
            continue;
        }
        std::fill(row, row + rowLo, kClear);
        std::fill(row + rowHi + 1, row + n, kClear);
        std::fill(acc.begin() + rowLo, acc.begin() + rowHi + 1, Accum{1.0, 0.0, {0.0, 0.0, 0.0}});
        for (const Span& s : spans) {
            const TriangleWidget& w = *s.w;
            for (int v = s.lo; v <= s.hi; ++v) {
                const double dist = std::abs(xs[v] - w.value);
                double a;
                if (s.halfWidth <= 0.0)
                    a = dist == 0.0 ? w.maxOpacity : 0.0;
                else
                    a = dist >= s.halfWidth ? 0.0 : w.maxOpacity * (1.0 - dist / s.halfWidth);
                if (a <= 0.0) continue;
                Accum& t = acc[v];
                t.transparency *= 1.0 - a;
                t.weight += a;
                for (int c = 0; c < 3; ++c) t.sum[c] += a * w.rgb[c];
            }
        }
        for (int v = rowLo; v <= rowHi; ++v) {
            const Accum& t = acc[v];
            if (t.weight <= 0.0) {
                row[v] = kClear;
                continue;
            }
            const double inv = 1.0 / t.weight;
            row[v] = {static_cast<float>(t.sum[0] * inv), static_cast<float>(t.sum[1] * inv),
                      static_cast<float>(t.sum[2] * inv), static_cast<float>(1.0 - t.transparency)};
        }
    }
}

}  // namespace

void buildLut(const TransferFunction& tf, const LutDomain& domain, Lut& out) {
    checkDomain(domain);
    out.domain = domain;
    out.rgba.resize(static_cast<std::size_t>(domain.valueBins) * domain.gradientBins);
    if (const auto* t1 = std::get_if<TransferFunction1D>(&tf))
        build1D(*t1, domain, out);
    else
        build2D(std::get<TransferFunction2D>(tf), domain, out);
}

Lut buildLut(const TransferFunction& tf, const LutDomain& domain) {
    Lut lut;
    buildLut(tf, domain, lut);
    return lut;
}

}  // namespace tfs
