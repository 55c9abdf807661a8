#include "tfs/edit/energy.h"

#include <cmath>

namespace tfs {

EditEnergy::EditEnergy(std::shared_ptr<const SimilarityMetric> metric,
                       std::vector<std::unique_ptr<PreparedSource>> sources,
                       std::vector<EnergyTerm> terms)
    : metric_(std::move(metric)), sources_(std::move(sources)), terms_(std::move(terms)) {
    for (const auto& t : terms_)
        if (t.source >= sources_.size()) throw Error("energy term names a missing source");
    for (const auto& s : sources_)
        if (!s->scorable()) throw InputError(s->problem());
}

EditEnergy::Value EditEnergy::evaluate(const Image& target) const {
    const auto prepared = metric_->prepareTarget(target);
    Value v;
    v.similarity.reserve(terms_.size());
    for (const auto& t : terms_) {
        const double s = metric_->score(*sources_[t.source], *prepared);
        v.similarity.push_back(s);
        v.energy += t.coefficient * std::fabs(t.target - s);
    }
    return v;
}

}  // namespace tfs
