#pragma once
// The TF producer's genome (paper 6.3): a transfer function as a bounded vector of opacities.
//   1D: the source TFs are Gaussian-smoothed, sampled at a spacing of one sigma (above the
//       Nyquist rate of the smoothed signal) where they vary and decimated where they are
//       linear; the positions are the union of these samples and of every source control
//       point, so linear combinations of the sources are represented exactly. Gene i is the
//       opacity at position i, bounded by [0, the largest source opacity there].
//       Colour rule: at each position the sources' colours mixed by weight u_k * opacity_k
//       (u = 1 until adoptLinear sets the best linear weights).
//   2D: one gene per Kniss widget of every source (its maximum opacity, in [0, 1]); widget
//       positions, shapes and colours are fixed.
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "tfs/optimize/optimizer.h"
#include "tfs/tf/transfer_function.h"

namespace tfs {

class TfEncoding {
  public:
    virtual ~TfEncoding() = default;
    [[nodiscard]] virtual std::size_t size() const = 0;
    [[nodiscard]] virtual const Bounds& bounds() const = 0;
    [[nodiscard]] virtual std::size_t sourceCount() const = 0;
    /// The TF a genome stands for (genes outside the bounds are clamped).
    [[nodiscard]] virtual TransferFunction decode(std::span<const double> genome) const = 0;
    /// The linear combination sum_k w_k TF_k (opacity clamped to 1), on the genome's positions.
    [[nodiscard]] virtual TransferFunction linearTf(std::span<const double> weights) const = 0;
    /// The genome closest to linearTf(weights) within the bounds.
    [[nodiscard]] virtual std::vector<double> linearGenome(
        std::span<const double> weights) const = 0;
    /// The genome closest to `tf` within the bounds (1D: its opacity at the positions; 2D: the
    /// maximum opacity of each widget, matched by index). Throws InputError for a TF of the
    /// other kind or, in 2D, with another number of widgets.
    [[nodiscard]] virtual std::vector<double> encode(const TransferFunction& tf) const = 0;
    /// Widens the bounds so linearGenome(weights) decodes to linearTf(weights) exactly, and mixes
    /// colours with these weights from now on (the best linear combination seeds the search).
    virtual void adoptLinear(std::span<const double> weights) = 0;
};

/// Throws InputError when `sources` is empty or mixes 1D and 2D TFs.
std::unique_ptr<TfEncoding> makeEncoding(const std::vector<TransferFunction>& sources);

/// The bands of a genome: maximal runs [first, second) of genes between valleys (genes under a
/// fifth of the smaller of the highest genes on either side) or zeros. 1D: opacity bands along
/// the value axis, such as skin and bone in one TF; 2D: widgets. Empty when there are fewer
/// than two bands.
std::vector<std::pair<std::size_t, std::size_t>> genomeBands(std::span<const double> genome);

/// The 1D encoding's sample positions for a set of sources (exposed for tests and the studio).
std::vector<double> genomePositions(const std::vector<TransferFunction1D>& sources);

}  // namespace tfs
