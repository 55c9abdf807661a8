// Optimal-transport TF interpolation. In 1D the optimal (Wasserstein-2) map between two mass
// distributions is the monotone rearrangement, so displacement interpolation needs no solver:
// the quantile functions are mixed. Everything works per mass quantile, which is why the result
// is built by walking levels u rather than values x.
#include "tfs/timeline/transport.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "tfs/core/error.h"
#include "tfs/timeline/interpolate.h"

namespace tfs::timeline {

namespace {

constexpr int kLevels = 256;            // uniform levels, and uniform value steps per keyframe
constexpr double kTolerance = 2e-4;     // decimation: opacity and colour error a point may leave
constexpr double kMassEpsilon = 1e-12;  // per unit of the domain: less is no mass at all

// A stretch of one TF's opacity with positive mass: linear from a0 at x0 to a1 at x1, holding
// the quantile levels u0..u1.
struct Piece {
    double x0, x1, a0, a1, u0, u1;
    [[nodiscard]] double slope() const { return (a1 - a0) / (x1 - x0); }
};

struct Distribution {
    double mass = 0;
    std::vector<Piece> pieces;  // ascending in x and in u; the levels run 0 .. 1 without gaps
};

// The opacity on [lo, hi] as a mass distribution. The TF is constant beyond its points, so
// its first and last values extend to the ends of the domain.
Distribution distribution(const TransferFunction1D& tf, double lo, double hi) {
    std::vector<std::pair<double, double>> knots;
    if (tf.opacity.front().x > lo) knots.push_back({lo, std::max(0.0, tf.opacity.front().alpha)});
    for (const OpacityPoint& p : tf.opacity) knots.push_back({p.x, std::max(0.0, p.alpha)});
    if (tf.opacity.back().x < hi) knots.push_back({hi, std::max(0.0, tf.opacity.back().alpha)});
    Distribution d;
    for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
        const auto [x0, a0] = knots[i];
        const auto [x1, a1] = knots[i + 1];
        const double m = 0.5 * (a0 + a1) * (x1 - x0);
        if (!(x1 > x0) || !(m > 0)) continue;
        d.pieces.push_back({x0, x1, a0, a1, d.mass, d.mass + m});
        d.mass += m;
    }
    for (Piece& p : d.pieces) {
        p.u0 /= d.mass;
        p.u1 /= d.mass;
    }
    if (!d.pieces.empty()) d.pieces.back().u1 = 1.0;
    return d;
}

// Offset s from the piece's start that holds mass m: a0 s + k s^2 / 2 = m, in the form that
// stays accurate for either sign of the slope k and for a0 = 0.
double offsetHolding(const Piece& p, double m) {
    if (!(m > 0)) return 0.0;
    const double k = p.slope();
    const double root = std::sqrt(std::max(0.0, p.a0 * p.a0 + 2.0 * k * m));
    const double denominator = p.a0 + root;
    const double s = denominator > 0 ? 2.0 * m / denominator : 0.0;
    return std::clamp(s, 0.0, p.x1 - p.x0);
}

struct QuantilePoint {
    double x, alpha;
};

QuantilePoint quantile(const Distribution& d, const Piece& p, double u) {
    // The ends exactly: the square root loses digits where the opacity reaches 0.
    if (u <= p.u0) return {p.x0, p.a0};
    if (u >= p.u1) return {p.x1, p.a1};
    const double s = offsetHolding(p, (u - p.u0) * d.mass);
    return {p.x0 + s, std::max(0.0, p.a0 + p.slope() * s)};
}

// The normalised CDF at x (used to place levels at even value steps).
double cdf(const Distribution& d, double x) {
    double u = 0;
    for (const Piece& p : d.pieces) {
        if (x <= p.x0) break;
        if (x >= p.x1) {
            u = p.u1;
            continue;
        }
        const double s = x - p.x0;
        return p.u0 + (p.a0 * s + 0.5 * p.slope() * s * s) / d.mass;
    }
    return u;
}

// The piece holding the open level interval around u.
const Piece& pieceAt(const Distribution& d, double u) {
    auto it = std::lower_bound(d.pieces.begin(), d.pieces.end(), u,
                               [](const Piece& p, double level) { return p.u1 < level; });
    return it == d.pieces.end() ? d.pieces.back() : *it;
}

struct Sample {
    double x, alpha;
    Rgb rgb;
};

// Drops the samples that linear interpolation between the kept neighbours reproduces within
// kTolerance in every channel. A step (two samples at one x) is kept unless both sides agree.
template <int N, typename Channels>
std::vector<std::size_t> decimate(const std::vector<Sample>& s, Channels channels) {
    std::vector<std::size_t> kept;
    if (s.empty()) return kept;
    auto differ = [&](std::size_t i, std::size_t j) {
        const auto a = channels(s[i]), b = channels(s[j]);
        for (int c = 0; c < N; ++c)
            if (std::abs(a[c] - b[c]) > kTolerance) return true;
        return false;
    };
    auto fits = [&](std::size_t from, std::size_t to) {
        const double dx = s[to].x - s[from].x;
        const auto a = channels(s[from]), b = channels(s[to]);
        for (std::size_t i = from + 1; i < to; ++i) {
            const double f = dx > 0 ? (s[i].x - s[from].x) / dx : 0.0;
            const auto v = channels(s[i]);
            for (int c = 0; c < N; ++c)
                if (std::abs(a[c] + f * (b[c] - a[c]) - v[c]) > kTolerance) return false;
        }
        return true;
    };
    kept.push_back(0);
    std::size_t anchor = 0;
    for (std::size_t i = 1; i < s.size(); ++i) {
        const bool last = i + 1 == s.size();
        if (s[i].x <= s[anchor].x) {  // a step at the anchor's x
            if (differ(anchor, i)) {
                kept.push_back(i);
                anchor = i;
            }
            continue;
        }
        if (last || s[i + 1].x <= s[i].x || !fits(anchor, i + 1)) {
            kept.push_back(i);
            anchor = i;
        }
    }
    return kept;
}

}  // namespace

TransferFunction1D transport(const TransferFunction1D& a, const TransferFunction1D& b, double t) {
    t = std::clamp(t, 0.0, 1.0);
    if (a.opacity.empty() || b.opacity.empty()) return lerp(a, b, t);
    const double lo = std::min(a.opacity.front().x, b.opacity.front().x);
    const double hi = std::max(a.opacity.back().x, b.opacity.back().x);
    if (!(hi > lo)) return lerp(a, b, t);
    const Distribution da = distribution(a, lo, hi), db = distribution(b, lo, hi);
    const double minimum = kMassEpsilon * (hi - lo);
    if (!(da.mass > minimum) || !(db.mass > minimum)) return lerp(a, b, t);

    // Levels: wherever either quantile function bends, evenly in mass, and evenly in value along
    // each keyframe (so that thin stretches of a long support are sampled too).
    std::vector<double> levels{0.0, 1.0};
    for (const Distribution* d : {&da, &db})
        for (const Piece& p : d->pieces) levels.push_back(p.u0);
    for (int j = 1; j < kLevels; ++j) {
        levels.push_back(static_cast<double>(j) / kLevels);
        const double x = lo + (hi - lo) * j / kLevels;
        levels.push_back(cdf(da, x));
        levels.push_back(cdf(db, x));
    }
    for (double& u : levels) u = std::clamp(u, 0.0, 1.0);
    std::sort(levels.begin(), levels.end());
    levels.erase(
        std::unique(levels.begin(), levels.end(), [](double p, double q) { return q - p < 1e-14; }),
        levels.end());

    // The transported opacity: the harmonic mean of both ends' opacities weighted by the mass
    // each end contributes (0 where an end with weight is transparent).
    const double wa = (1.0 - t) * da.mass, wb = t * db.mass;
    auto sample = [&](const Piece& pa, const Piece& pb, double u) {
        const QuantilePoint qa = quantile(da, pa, u), qb = quantile(db, pb, u);
        double denominator = 0;
        bool transparent = false;
        for (auto [w, alpha] : {std::pair{wa, qa.alpha}, std::pair{wb, qb.alpha}}) {
            if (!(w > 0)) continue;
            if (!(alpha > 0))
                transparent = true;
            else
                denominator += w / alpha;
        }
        Sample s;
        s.x = (1.0 - t) * qa.x + t * qb.x;
        s.alpha =
            transparent || !(denominator > 0) ? 0.0 : std::clamp((wa + wb) / denominator, 0.0, 1.0);
        const Rgb ca = a.colorAt(qa.x), cb = b.colorAt(qb.x);
        for (int c = 0; c < 3; ++c) s.rgb[c] = static_cast<float>((1.0 - t) * ca[c] + t * cb[c]);
        return s;
    };

    // Walk the level intervals; both quantile functions change piece only at a level, so each
    // interval lies inside one piece of each, and a change of piece is where the transported
    // support may have a gap.
    std::vector<Sample> samples;
    const double gap = 1e-9 * (hi - lo);
    const Piece* prevA = nullptr;
    const Piece* prevB = nullptr;
    for (std::size_t j = 0; j + 1 < levels.size(); ++j) {
        const double mid = 0.5 * (levels[j] + levels[j + 1]);
        const Piece& pa = pieceAt(da, mid);
        const Piece& pb = pieceAt(db, mid);
        if (&pa != prevA || &pb != prevB) {
            const Sample start = sample(pa, pb, levels[j]);
            if (!samples.empty() && start.x - samples.back().x > gap) {
                const Sample left = samples.back();
                samples.push_back({left.x, 0.0, left.rgb});
                samples.push_back({start.x, 0.0, start.rgb});
            }
            samples.push_back(start);
            prevA = &pa;
            prevB = &pb;
        }
        samples.push_back(sample(pa, pb, levels[j + 1]));
    }
    // Transparent outside the transported support, inside the domain.
    if (samples.front().x > lo + gap) {
        const Sample first = samples.front();
        samples.insert(samples.begin(), {{lo, 0.0, first.rgb}, {first.x, 0.0, first.rgb}});
    }
    if (samples.back().x < hi - gap) {
        const Sample last = samples.back();
        samples.push_back({last.x, 0.0, last.rgb});
        samples.push_back({hi, 0.0, last.rgb});
    }
    for (std::size_t i = 1; i < samples.size(); ++i)  // rounding must not unsort them
        samples[i].x = std::max(samples[i].x, samples[i - 1].x);

    TransferFunction1D out;
    out.name = a.name;
    out.colorSpace = a.colorSpace;
    for (std::size_t i :
         decimate<1>(samples, [](const Sample& s) { return std::array<double, 1>{s.alpha}; }))
        out.opacity.push_back({samples[i].x, samples[i].alpha});
    // Colour only where it can be seen: the zero-opacity padding repeats its neighbours' colours.
    for (std::size_t i : decimate<3>(samples, [](const Sample& s) {
             return std::array<double, 3>{s.rgb[0], s.rgb[1], s.rgb[2]};
         }))
        out.color.push_back({samples[i].x, samples[i].rgb});
    return out;
}

WidgetMatching matchWidgets(const TransferFunction2D& a, const TransferFunction2D& b) {
    // Centres in (value, gradient) space, each axis scaled by the extent of all widgets.
    double vLo = std::numeric_limits<double>::infinity(), vHi = -vLo, gHi = 0;
    for (const auto* tf : {&a, &b})
        for (const TriangleWidget& w : tf->widgets) {
            vLo = std::min(vLo, w.value - 0.5 * w.width);
            vHi = std::max(vHi, w.value + 0.5 * w.width);
            gHi = std::max(gHi, w.height);
        }
    const double vScale = vHi > vLo ? vHi - vLo : 1.0, gScale = gHi > 0 ? gHi : 1.0;
    const bool flip = a.widgets.size() > b.widgets.size();  // rows: the shorter list
    const auto& rows = flip ? b.widgets : a.widgets;
    const auto& cols = flip ? a.widgets : b.widgets;
    const int n = static_cast<int>(rows.size()), m = static_cast<int>(cols.size());
    auto cost = [&](int i, int j) {
        const double dv = (rows[i].value - cols[j].value) / vScale;
        const double dg = 0.5 * (rows[i].height - cols[j].height) / gScale;
        return dv * dv + dg * dg;
    };
    // Hungarian method with potentials (rows 1..n, columns 1..m, n <= m; column 0 is the start).
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
    std::vector<int> owner(m + 1, 0), way(m + 1, 0);
    for (int i = 1; i <= n; ++i) {
        owner[0] = i;
        int j0 = 0;
        std::vector<double> minv(m + 1, inf);
        std::vector<bool> used(m + 1, false);
        do {
            used[j0] = true;
            const int i0 = owner[j0];
            double delta = inf;
            int j1 = 0;
            for (int j = 1; j <= m; ++j) {
                if (used[j]) continue;
                const double reduced = cost(i0 - 1, j - 1) - u[i0] - v[j];
                if (reduced < minv[j]) {
                    minv[j] = reduced;
                    way[j] = j0;
                }
                if (minv[j] < delta) {
                    delta = minv[j];
                    j1 = j;
                }
            }
            for (int j = 0; j <= m; ++j) {
                if (used[j]) {
                    u[owner[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
        } while (owner[j0] != 0);
        do {
            const int j1 = way[j0];
            owner[j0] = owner[j1];
            j0 = j1;
        } while (j0 != 0);
    }
    std::vector<int> rowToCol(static_cast<std::size_t>(n), -1);
    std::vector<bool> colUsed(static_cast<std::size_t>(m), false);
    for (int j = 1; j <= m; ++j)
        if (owner[j] != 0) {
            rowToCol[static_cast<std::size_t>(owner[j] - 1)] = j - 1;
            colUsed[static_cast<std::size_t>(j - 1)] = true;
        }
    WidgetMatching out;
    std::vector<int> bOfA(a.widgets.size(), -1);
    for (int i = 0; i < n; ++i) {
        const int j = rowToCol[static_cast<std::size_t>(i)];
        if (flip)
            bOfA[static_cast<std::size_t>(j)] = i;
        else
            bOfA[static_cast<std::size_t>(i)] = j;
    }
    std::vector<bool> bMatched(b.widgets.size(), false);
    for (std::size_t i = 0; i < a.widgets.size(); ++i) {
        if (bOfA[i] < 0) {
            out.unmatchedA.push_back(static_cast<int>(i));
            continue;
        }
        out.matched.push_back({static_cast<int>(i), bOfA[i]});
        bMatched[static_cast<std::size_t>(bOfA[i])] = true;
    }
    for (std::size_t j = 0; j < b.widgets.size(); ++j)
        if (!bMatched[j]) out.unmatchedB.push_back(static_cast<int>(j));
    return out;
}

TransferFunction2D transport(const TransferFunction2D& a, const TransferFunction2D& b, double t) {
    t = std::clamp(t, 0.0, 1.0);
    const WidgetMatching match = matchWidgets(a, b);
    TransferFunction2D out;
    out.name = a.name;
    auto mix = [t](double x, double y) { return (1.0 - t) * x + t * y; };
    for (auto [i, j] : match.matched) {
        const TriangleWidget& wa = a.widgets[static_cast<std::size_t>(i)];
        const TriangleWidget& wb = b.widgets[static_cast<std::size_t>(j)];
        TriangleWidget w;
        w.value = mix(wa.value, wb.value);
        w.width = mix(wa.width, wb.width);
        w.height = mix(wa.height, wb.height);
        w.baseWidth = std::min(mix(wa.baseWidth, wb.baseWidth), w.width);
        for (int c = 0; c < 3; ++c) w.rgb[c] = static_cast<float>(mix(wa.rgb[c], wb.rgb[c]));
        w.maxOpacity = mix(wa.maxOpacity, wb.maxOpacity);
        out.widgets.push_back(w);
    }
    for (int i : match.unmatchedA) {
        TriangleWidget w = a.widgets[static_cast<std::size_t>(i)];
        w.maxOpacity *= 1.0 - t;
        out.widgets.push_back(w);
    }
    for (int j : match.unmatchedB) {
        TriangleWidget w = b.widgets[static_cast<std::size_t>(j)];
        w.maxOpacity *= t;
        out.widgets.push_back(w);
    }
    return out;
}

TransferFunction transport(const TransferFunction& a, const TransferFunction& b, double t) {
    if (is2D(a) != is2D(b))
        throw InputError("", "cannot interpolate a 1D transfer function with a 2D one");
    if (is2D(a))
        return transport(std::get<TransferFunction2D>(a), std::get<TransferFunction2D>(b), t);
    return transport(std::get<TransferFunction1D>(a), std::get<TransferFunction1D>(b), t);
}

}  // namespace tfs::timeline
