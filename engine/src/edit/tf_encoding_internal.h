#pragma once
#include "tfs/edit/tf_encoding.h"

namespace tfs {

class Encoding1D final : public TfEncoding {
  public:
    explicit Encoding1D(std::vector<TransferFunction1D> sources);
    [[nodiscard]] std::size_t size() const override { return bounds_.upper.size(); }
    [[nodiscard]] const Bounds& bounds() const override { return bounds_; }
    [[nodiscard]] std::size_t sourceCount() const override { return sources_.size(); }
    [[nodiscard]] TransferFunction decode(std::span<const double> genome) const override;
    [[nodiscard]] TransferFunction linearTf(std::span<const double> weights) const override;
    [[nodiscard]] std::vector<double> linearGenome(std::span<const double> weights) const override;
    void adoptLinear(std::span<const double> weights) override;
    [[nodiscard]] std::vector<double> encode(const TransferFunction& tf) const override;

  private:
    void rebuildGenes();
    /// Per position: the sources' colours weighted by weights[k] * opacity_k.
    [[nodiscard]] std::vector<Rgb> mixColours(std::span<const double> weights) const;
    [[nodiscard]] std::vector<double> linearOpacity(std::span<const double> weights) const;
    [[nodiscard]] TransferFunction1D assemble(const std::vector<double>& opacity,
                                              const std::vector<Rgb>& colour) const;

    std::vector<TransferFunction1D> sources_;
    std::vector<double> positions_;
    std::vector<std::vector<double>> opacity_;  ///< [source][position], unsmoothed
    std::vector<std::vector<Rgb>> color_;       ///< [source][position]
    std::vector<double> maxOpacity_;            ///< per position: the gene's upper bound
    std::vector<double> colourWeights_;         ///< u_k of the colour rule
    std::vector<Rgb> mixedColour_;              ///< per position
    std::vector<int> geneOf_;                   ///< per position: gene index or -1 (pinned 0)
    Bounds bounds_;
};

class Encoding2D final : public TfEncoding {
  public:
    explicit Encoding2D(const std::vector<TransferFunction2D>& sources);
    [[nodiscard]] std::size_t size() const override { return widgets_.size(); }
    [[nodiscard]] const Bounds& bounds() const override { return bounds_; }
    [[nodiscard]] std::size_t sourceCount() const override { return sourceCount_; }
    [[nodiscard]] TransferFunction decode(std::span<const double> genome) const override;
    [[nodiscard]] TransferFunction linearTf(std::span<const double> weights) const override;
    [[nodiscard]] std::vector<double> linearGenome(std::span<const double> weights) const override;
    void adoptLinear(std::span<const double>) override {}  // every linear genome fits [0, 1]
    [[nodiscard]] std::vector<double> encode(const TransferFunction& tf) const override;

  private:
    std::vector<TriangleWidget> widgets_;
    std::vector<std::size_t> sourceOf_;
    std::size_t sourceCount_ = 0;
    Bounds bounds_;
};

}  // namespace tfs
