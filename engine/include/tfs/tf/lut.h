#pragma once
// A classification table: a TF sampled on a regular (value x gradient-magnitude) grid. Both
// render paths classify through it, so a TF of any kind costs one lookup per sample.
#include <array>
#include <vector>

#include "tfs/tf/transfer_function.h"

namespace tfs {

/// The grid a TF is sampled on. A 1D TF uses gradientBins = 1.
struct LutDomain {
    float valueMin = 0.0f;
    float valueMax = 1.0f;
    int valueBins = 4096;
    float gradientMax = 1.0f;  ///< gradient magnitudes >= this fall in the last bin
    int gradientBins = 1;

    /// Continuous bin coordinate, clamped; NaN (from an overflowing sample) goes to bin 0.
    [[nodiscard]] float valueToBin(float v) const {
        const float t = (v - valueMin) / (valueMax - valueMin) * (valueBins - 1);
        return t > 0.0f ? (t < valueBins - 1 ? t : float(valueBins - 1)) : 0.0f;
    }
    [[nodiscard]] int gradientToBin(float g) const {
        if (gradientBins <= 1) return 0;
        const float t = g / gradientMax * gradientBins;
        return t > 0.0f ? (t < gradientBins - 1 ? static_cast<int>(t) : gradientBins - 1) : 0;
    }
    [[nodiscard]] double binValue(int bin) const {
        return valueMin + (valueMax - valueMin) * bin / double(valueBins - 1);
    }
    [[nodiscard]] double binGradient(int bin) const {  ///< centre of a gradient bin
        return gradientBins <= 1 ? 0.0 : (bin + 0.5) * gradientMax / gradientBins;
    }
    friend bool operator==(const LutDomain&, const LutDomain&) = default;
};

/// rgba[g * valueBins + v]: colour (not premultiplied) and opacity per unit distance.
struct Lut {
    LutDomain domain;
    std::vector<std::array<float, 4>> rgba;

    [[nodiscard]] const std::array<float, 4>& at(int valueBin, int gradientBin) const {
        return rgba[static_cast<std::size_t>(gradientBin) * domain.valueBins + valueBin];
    }
};

/// Samples the TF on the domain. A 1D TF on a domain with gradientBins > 1 repeats per row.
/// Every entry equals direct evaluation (colorAt/opacityAt, rgbaAt) at (binValue(v),
/// binGradient(g)) up to float rounding. Throws InputError on a bad domain: valueBins or
/// gradientBins < 1, more than 2^26 entries, non-finite bounds, valueMax < valueMin, or gradientMax
/// <= 0 with gradientBins > 1.
Lut buildLut(const TransferFunction& tf, const LutDomain& domain);
/// The same, reusing out.rgba's storage: the optimizer rebuilds LUTs thousands of times.
void buildLut(const TransferFunction& tf, const LutDomain& domain, Lut& out);

}  // namespace tfs
