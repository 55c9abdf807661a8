// 1D genome: opacities at adaptively chosen value positions (see tf_encoding.h).
#include <algorithm>
#include <cmath>

#include "tf_encoding_internal.h"
#include "tfs/core/error.h"

namespace tfs {
namespace {

constexpr int kFineSamples = 2048;           // grid the smoothing works on
constexpr double kSigmaShare = 1.0 / 256.0;  // Gaussian sigma as a share of the value range
constexpr double kLinearTolerance = 0.005;   // decimation: max opacity error of dropping a sample

std::pair<double, double> valueSpan(const std::vector<TransferFunction1D>& sources) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& tf : sources) {
        for (const auto& p : tf.opacity) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
        for (const auto& p : tf.color) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
    }
    if (!(hi > lo)) hi = lo + 1.0;
    return {lo, hi};
}

std::vector<double> smoothed(const TransferFunction1D& tf, double lo, double dx, double sigma) {
    std::vector<double> raw(kFineSamples), out(kFineSamples);
    for (int i = 0; i < kFineSamples; ++i) raw[i] = tf.opacityAt(lo + i * dx);
    const int radius = static_cast<int>(std::ceil(3.0 * sigma / dx));
    std::vector<double> kernel(2 * radius + 1);
    double sum = 0;
    for (int k = -radius; k <= radius; ++k)
        sum += kernel[k + radius] = std::exp(-0.5 * (k * dx / sigma) * (k * dx / sigma));
    for (double& k : kernel) k /= sum;
    for (int i = 0; i < kFineSamples; ++i) {
        double acc = 0;
        for (int k = -radius; k <= radius; ++k)
            acc += kernel[k + radius] * raw[std::clamp(i + k, 0, kFineSamples - 1)];
        out[i] = acc;
    }
    return out;
}

// Keeps samples at one-sigma spacing, then drops those the straight line through their
// neighbours already predicts: adaptive, never coarser than the smoothed signal needs.
std::vector<double> adaptiveSamples(const std::vector<double>& s, double lo, double dx,
                                    double sigma) {
    const int stride = std::max(1, static_cast<int>(sigma / dx));
    std::vector<int> keep;
    for (int i = 0; i < kFineSamples; i += stride) keep.push_back(i);
    if (keep.back() != kFineSamples - 1) keep.push_back(kFineSamples - 1);
    std::vector<int> out{keep.front()};
    for (std::size_t j = 1; j + 1 < keep.size(); ++j) {
        const int a = out.back(), b = keep[j + 1];
        bool needed = false;
        for (int i = a + 1; i < b && !needed; ++i) {
            const double t = double(i - a) / (b - a);
            needed = std::fabs(s[a] + t * (s[b] - s[a]) - s[i]) > kLinearTolerance;
        }
        if (needed) out.push_back(keep[j]);
    }
    out.push_back(keep.back());
    std::vector<double> xs;
    for (int i : out) xs.push_back(lo + i * dx);
    return xs;
}

}  // namespace

std::vector<double> genomePositions(const std::vector<TransferFunction1D>& sources) {
    const auto [lo, hi] = valueSpan(sources);
    const double dx = (hi - lo) / (kFineSamples - 1);
    const double sigma = (hi - lo) * kSigmaShare;
    std::vector<double> xs;
    for (const auto& tf : sources) {
        for (const auto& p : tf.opacity) xs.push_back(p.x);
        for (const auto& p : tf.color) xs.push_back(p.x);
        const auto s = smoothed(tf, lo, dx, sigma);
        const auto a = adaptiveSamples(s, lo, dx, sigma);
        xs.insert(xs.end(), a.begin(), a.end());
    }
    std::sort(xs.begin(), xs.end());
    const double merge = 1e-9 * (hi - lo);
    xs.erase(std::unique(xs.begin(), xs.end(), [&](double a, double b) { return b - a <= merge; }),
             xs.end());
    return xs;
}

Encoding1D::Encoding1D(std::vector<TransferFunction1D> sources) : sources_(std::move(sources)) {
    positions_ = genomePositions(sources_);
    const auto [lo, hi] = valueSpan(sources_);
    const double dx = (hi - lo) / (kFineSamples - 1);
    const double sigma = (hi - lo) * kSigmaShare;
    const std::size_t n = positions_.size();
    opacity_.assign(sources_.size(), std::vector<double>(n));
    color_.assign(sources_.size(), std::vector<Rgb>(n));
    maxOpacity_.assign(n, 0.0);
    for (std::size_t k = 0; k < sources_.size(); ++k) {
        const auto s = smoothed(sources_[k], lo, dx, sigma);
        for (std::size_t i = 0; i < n; ++i) {
            const double x = positions_[i];
            opacity_[k][i] = sources_[k].opacityAt(x);
            color_[k][i] = sources_[k].colorAt(x);
            const double f = std::clamp((x - lo) / dx, 0.0, double(kFineSamples - 1));
            const int f0 = std::min(static_cast<int>(f), kFineSamples - 2);
            const double sm = s[f0] + (f - f0) * (s[f0 + 1] - s[f0]);
            // The smoothed tails reach into values no source shows (air, for a skin TF); opacity
            // there adds nothing any source has, so only the sources' own support carries genes.
            if (opacity_[k][i] > 0.0)
                maxOpacity_[i] = std::max({maxOpacity_[i], opacity_[k][i], sm});
        }
    }
    colourWeights_.assign(sources_.size(), 1.0);
    rebuildGenes();
}

void Encoding1D::rebuildGenes() {
    geneOf_.assign(positions_.size(), -1);
    bounds_.lower.clear();
    bounds_.upper.clear();
    for (std::size_t i = 0; i < positions_.size(); ++i) {
        if (maxOpacity_[i] <= 1e-6) continue;  // pinned at zero: no gene
        geneOf_[i] = static_cast<int>(bounds_.upper.size());
        bounds_.lower.push_back(0.0);
        bounds_.upper.push_back(std::min(1.0, maxOpacity_[i]));
    }
    if (bounds_.upper.empty()) throw InputError("the source TFs are fully transparent");
    mixedColour_ = mixColours(colourWeights_);
}

std::vector<Rgb> Encoding1D::mixColours(std::span<const double> weights) const {
    // Colour where the sources are opaque: their colours weighted by u_k * opacity_k. Where all
    // are transparent the colour is invisible at that point but still shades the interpolation
    // towards its neighbours, so it copies the nearest weighted position's colour.
    const std::size_t n = positions_.size();
    std::vector<Rgb> mixed(n, Rgb{0, 0, 0});
    std::vector<bool> weighted(n, false);
    for (std::size_t i = 0; i < n; ++i) {
        double w = 0, r = 0, g = 0, b = 0;
        for (std::size_t k = 0; k < sources_.size(); ++k) {
            const double a = weights[k] * opacity_[k][i];
            const Rgb& c = color_[k][i];
            w += a, r += a * c[0], g += a * c[1], b += a * c[2];
        }
        if (w > 1e-9) {
            mixed[i] = {float(r / w), float(g / w), float(b / w)};
            weighted[i] = true;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (weighted[i]) continue;
        std::size_t best = n;
        for (std::size_t d = 1; d < n && best == n; ++d) {
            if (i >= d && weighted[i - d])
                best = i - d;
            else if (i + d < n && weighted[i + d])
                best = i + d;
        }
        mixed[i] = best < n ? mixed[best] : color_[0][i];
    }
    return mixed;
}

TransferFunction1D Encoding1D::assemble(const std::vector<double>& opacity,
                                        const std::vector<Rgb>& colour) const {
    TransferFunction1D tf;
    tf.name = "tfstudio edit";
    tf.opacity.reserve(positions_.size());
    tf.color.reserve(positions_.size());
    for (std::size_t i = 0; i < positions_.size(); ++i) {
        tf.opacity.push_back({positions_[i], opacity[i]});
        tf.color.push_back({positions_[i], colour[i]});
    }
    return tf;
}

TransferFunction Encoding1D::decode(std::span<const double> genome) const {
    if (genome.size() != size()) throw Error("decode: genome has the wrong size");
    std::vector<double> opacity(positions_.size(), 0.0);
    for (std::size_t i = 0; i < positions_.size(); ++i)
        if (geneOf_[i] >= 0)
            opacity[i] = std::clamp(genome[geneOf_[i]], 0.0, bounds_.upper[geneOf_[i]]);
    return assemble(opacity, mixedColour_);
}

std::vector<double> Encoding1D::linearOpacity(std::span<const double> weights) const {
    if (weights.size() != sources_.size()) throw Error("linear: one weight per source needed");
    std::vector<double> opacity(positions_.size(), 0.0);
    for (std::size_t i = 0; i < positions_.size(); ++i) {
        for (std::size_t k = 0; k < sources_.size(); ++k) opacity[i] += weights[k] * opacity_[k][i];
        opacity[i] = std::clamp(opacity[i], 0.0, 1.0);
    }
    return opacity;
}

TransferFunction Encoding1D::linearTf(std::span<const double> weights) const {
    if (weights.size() != sources_.size()) throw Error("linear: one weight per source needed");
    return assemble(linearOpacity(weights), mixColours(weights));
}

std::vector<double> Encoding1D::linearGenome(std::span<const double> weights) const {
    const auto opacity = linearOpacity(weights);
    std::vector<double> genome(size());
    for (std::size_t i = 0; i < positions_.size(); ++i)
        if (geneOf_[i] >= 0) genome[geneOf_[i]] = std::min(opacity[i], bounds_.upper[geneOf_[i]]);
    return genome;
}

std::vector<double> Encoding1D::encode(const TransferFunction& tf) const {
    if (!std::holds_alternative<TransferFunction1D>(tf))
        throw InputError("cannot encode a 2D TF on a 1D genome");
    const auto& t = std::get<TransferFunction1D>(tf);
    std::vector<double> genome(size());
    for (std::size_t i = 0; i < positions_.size(); ++i)
        if (geneOf_[i] >= 0)
            genome[geneOf_[i]] =
                std::clamp(t.opacityAt(positions_[i]), 0.0, bounds_.upper[geneOf_[i]]);
    return genome;
}

void Encoding1D::adoptLinear(std::span<const double> weights) {
    const auto opacity = linearOpacity(weights);
    for (std::size_t i = 0; i < positions_.size(); ++i)
        maxOpacity_[i] = std::max(maxOpacity_[i], opacity[i]);
    colourWeights_.assign(weights.begin(), weights.end());
    rebuildGenes();
}

}  // namespace tfs
