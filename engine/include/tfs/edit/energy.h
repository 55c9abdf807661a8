#pragma once
// Edits as energies (paper section 4). Every term has the form c * |t - S|, S the similarity of
// the target image to one prepared source (an image with an optional mask):
//   fuse    (eq. 1)  c = t = V_k      (the vote)
//   blend   (eq. 2)  c = t = alpha_k
//   delete  (eq. 3)  region A: c = 1, t = 0 (gives S_A); region B: c = 1, t = 1 (gives 1 - S_B)
// and the mixed edit (eq. 4) is their sum. The timeline adds terms with c != t (targets mapped
// onto the reachable range).
#include <memory>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/similarity/metric.h"

namespace tfs {

struct EnergyTerm {
    std::size_t source = 0;    ///< index into the prepared sources
    double coefficient = 1.0;  ///< c
    double target = 1.0;       ///< t
};

class EditEnergy {
  public:
    /// Throws InputError when a term names a missing source or a source is not scorable
    /// (its problem(), e.g. no edges inside its mask).
    EditEnergy(std::shared_ptr<const SimilarityMetric> metric,
               std::vector<std::unique_ptr<PreparedSource>> sources, std::vector<EnergyTerm> terms);

    struct Value {
        double energy = 0;
        std::vector<double> similarity;  ///< per term
    };
    /// Thread-safe. Throws InputError when the target's size differs from the sources'.
    [[nodiscard]] Value evaluate(const Image& target) const;

    [[nodiscard]] const SimilarityMetric& metric() const { return *metric_; }
    [[nodiscard]] const std::vector<EnergyTerm>& terms() const { return terms_; }
    [[nodiscard]] const PreparedSource& source(std::size_t i) const { return *sources_[i]; }
    [[nodiscard]] std::size_t sourceCount() const { return sources_.size(); }

  private:
    std::shared_ptr<const SimilarityMetric> metric_;
    std::vector<std::unique_ptr<PreparedSource>> sources_;
    std::vector<EnergyTerm> terms_;
};

}  // namespace tfs
