#include "tf_projection.h"

#include <algorithm>
#include <cmath>

namespace tfs::detail {

namespace {

constexpr int kValueSamples = 129;
constexpr int kGradientSamples = 32;

}  // namespace

TransferFunction1D projectTo1D(const TransferFunction2D& tf) {
    TransferFunction1D out;
    out.name = tf.name;
    if (tf.widgets.empty()) {
        out.color = {{0.0, {0.0f, 0.0f, 0.0f}}};
        out.opacity = {{0.0, 0.0}};
        return out;
    }
    // Sample values evenly over the widgets' span, plus every centre and edge so that peaks and
    // feet are exact; sample gradients evenly plus every widget's top, where it is widest.
    double lo = tf.widgets.front().value;
    double hi = lo;
    double gTop = 0.0;
    std::vector<double> xs;
    std::vector<double> gs;
    for (const TriangleWidget& w : tf.widgets) {
        const double half = 0.5 * std::max(w.width, w.baseWidth);
        lo = std::min(lo, w.value - half);
        hi = std::max(hi, w.value + half);
        gTop = std::max(gTop, w.height);
        xs.insert(xs.end(), {w.value - half, w.value, w.value + half});
        gs.push_back(w.height);
    }
    for (int i = 0; i < kValueSamples; ++i) xs.push_back(lo + (hi - lo) * i / (kValueSamples - 1));
    for (int j = 0; j <= kGradientSamples; ++j) gs.push_back(gTop * j / kGradientSamples);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());

    // Opacity in double (opacityAt) so that a widget's peak is written exactly.
    std::vector<double> alpha(xs.size(), 0.0);
    std::vector<Rgb> rgb(xs.size(), Rgb{0.0f, 0.0f, 0.0f});
    for (std::size_t i = 0; i < xs.size(); ++i)
        for (double g : gs) {
            const double a = tf.opacityAt(xs[i], g);
            if (a <= alpha[i]) continue;
            alpha[i] = a;
            const std::array<float, 4> c = tf.rgbaAt(xs[i], g);
            rgb[i] = {c[0], c[1], c[2]};
        }
    // Transparent samples take the nearest opaque colour so ParaView's colour bar does not dip
    // to black between widgets.
    for (std::size_t i = 0; i < xs.size(); ++i) {
        if (alpha[i] > 0.0) continue;
        std::size_t nearest = xs.size();
        for (std::size_t k = 0; k < xs.size(); ++k)
            if (alpha[k] > 0.0 &&
                (nearest == xs.size() || std::abs(xs[k] - xs[i]) < std::abs(xs[nearest] - xs[i])))
                nearest = k;
        if (nearest != xs.size()) rgb[i] = rgb[nearest];
    }
    for (std::size_t i = 0; i < xs.size(); ++i) {
        out.color.push_back({xs[i], rgb[i]});
        out.opacity.push_back({xs[i], alpha[i]});
    }
    return out;
}

}  // namespace tfs::detail
