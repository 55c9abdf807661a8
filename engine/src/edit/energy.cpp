#include "tfs/edit/energy.h"

#include <algorithm>
#include <cmath>

#include "tfs/core/color.h"
#include "tfs/core/error.h"
#include "tfs/tf/lut.h"

namespace tfs {

std::string EnergySpec::name() const {
    return metric + (visibility ? "+visibility" : "") + (smooth ? "+smooth" : "");
}

std::string defaultEnergy() { return EnergySpec{}.name(); }

std::vector<std::string> energyNames() {
    std::vector<std::string> names = metricNames();
    names.push_back(defaultEnergy());
    names.push_back(defaultEnergy() + "+smooth");
    return names;
}

EnergySpec parseEnergy(std::string_view name) {
    EnergySpec spec;
    spec.visibility = spec.smooth = false;
    const std::size_t plus = name.find('+');
    spec.metric = std::string(name.substr(0, plus));
    (void)makeMetric(spec.metric);  // throws for an unknown metric, naming the known ones
    const bool more = plus != std::string_view::npos;
    std::string_view rest = more ? name.substr(plus + 1) : "";
    while (more) {
        const std::size_t next = rest.find('+');
        const std::string_view part = rest.substr(0, next);
        if (part == "visibility" && !spec.visibility)
            spec.visibility = true;
        else if (part == "smooth" && !spec.smooth)
            spec.smooth = true;
        else
            throw InputError("energy '" + std::string(name) + "': unknown or repeated term '" +
                             std::string(part) +
                             "' (a metric may be followed by +visibility and +smooth, e.g. " +
                             defaultEnergy() + ")");
        if (next == std::string_view::npos) break;
        rest = rest.substr(next + 1);
    }
    return spec;
}

std::optional<BlendProgressTerm> makeBlendProgress(std::size_t termA, std::size_t termB,
                                                   const Image& a, const Image& b,
                                                   const Mask* region, double target) {
    if (a.width != b.width || a.height != b.height)
        throw Error("makeBlendProgress: the images differ in size");
    BlendProgressTerm t;
    t.termA = termA;
    t.termB = termB;
    t.target = target;
    t.labA = toLab(a);
    t.toB = toLab(b);
    const std::size_t pixels = t.toB.size() / 3;
    t.length.assign(pixels, 0.0f);
    double norm = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        float* d = &t.toB[3 * p];
        double squared = 0;
        for (int q = 0; q < 3; ++q) {
            d[q] -= t.labA[3 * p + q];
            squared += double(d[q]) * d[q];
        }
        // Under 1 delta E apart (or outside the region) the pixel says nothing about progress.
        if (squared < 1.0 || (region && !region->values[p])) {
            d[0] = d[1] = d[2] = 0.0f;
            continue;
        }
        for (int q = 0; q < 3; ++q) d[q] = static_cast<float>(d[q] / squared);
        t.length[p] = static_cast<float>(std::sqrt(squared));
        norm += t.length[p];
    }
    // Less than 1/100 delta E per pixel on average: nothing to blend between.
    if (!(norm > 0.01 * double(pixels))) return std::nullopt;
    t.norm = norm;
    return t;
}

double blendProgress(const BlendProgressTerm& term, const Image& target) {
    const std::vector<float> lab = toLab(target);
    if (lab.size() != term.labA.size())
        throw InputError("target is " + std::to_string(target.width) + "x" +
                         std::to_string(target.height) + ", not the blend sources' size");
    double sum = 0;
    for (std::size_t p = 0; p < term.length.size(); ++p) {
        if (term.length[p] == 0.0f) continue;
        const std::size_t i = 3 * p;
        const double along = (lab[i] - term.labA[i]) * term.toB[i] +
                             (lab[i + 1] - term.labA[i + 1]) * term.toB[i + 1] +
                             (lab[i + 2] - term.labA[i + 2]) * term.toB[i + 2];
        sum += term.length[p] * std::clamp(along, -0.5, 1.5);
    }
    return sum / term.norm;
}

double presence(const VisibilityTerm& term, const VisibleWeights& visible) {
    const double w = visible.sum(term.column, term.region ? &*term.region : nullptr);
    return std::clamp((w - term.low) / (term.high - term.low), 0.0, 1.0);
}

EditEnergy::EditEnergy(std::shared_ptr<const SimilarityMetric> metric,
                       std::vector<std::unique_ptr<PreparedSource>> sources,
                       std::vector<EnergyTerm> terms, std::vector<VisibilityTerm> visibility,
                       double visibilityWeight, std::vector<BlendProgressTerm> progress)
    : metric_(std::move(metric)),
      sources_(std::move(sources)),
      terms_(std::move(terms)),
      visibility_(std::move(visibility)),
      visibilityWeight_(visibilityWeight),
      progress_(std::move(progress)) {
    for (const auto& t : terms_)
        if (t.source >= sources_.size()) throw Error("energy term names a missing source");
    for (const auto& v : visibility_)
        if (v.term >= terms_.size() || !(v.high > v.low) || !(v.share > 0))
            throw Error("visibility term names a missing term or has an empty range");
    for (const auto& p : progress_)
        if (p.termA >= terms_.size() || p.termB >= terms_.size())
            throw Error("blend progress term names a missing term");
    for (const auto& s : sources_)
        if (!s->scorable()) throw InputError(s->problem());
}

EditEnergy::Value EditEnergy::evaluate(const Image& target, const VisibleWeights* visible) const {
    const auto prepared = metric_->prepareTarget(target);
    Value v;
    v.similarity.reserve(terms_.size());
    for (const auto& t : terms_) {
        const double s = metric_->score(*sources_[t.source], *prepared);
        v.similarity.push_back(s);
        v.image += t.coefficient * std::fabs(t.target - s);
    }
    v.presence.assign(terms_.size(), -1.0);
    if (visible != nullptr && visibilityWeight_ > 0.0) {
        for (const auto& t : visibility_) {
            const double p = presence(t, *visible);
            v.presence[t.term] = p;
            v.visibility += t.coefficient * std::max(0.0, t.share - p) / t.share;
        }
        v.visibility *= visibilityWeight_;
    }
    if (visibilityWeight_ > 0.0) {
        double progress = 0;
        for (const auto& t : progress_) {
            const double p = blendProgress(t, target);
            v.presence[t.termA] = 1.0 - p;
            v.presence[t.termB] = p;
            progress += std::fabs(p - t.target);
        }
        v.visibility += visibilityWeight_ * progress;
    }
    v.energy = v.image + v.visibility;
    return v;
}

double opacityVariation(const Lut& lut) {
    const int nv = lut.domain.valueBins;
    double sum = 0;
    for (int g = 0; g < lut.domain.gradientBins; ++g)
        for (int v = 1; v < nv; ++v)
            sum += std::fabs(double(lut.at(v, g)[3]) - double(lut.at(v - 1, g)[3]));
    return sum;
}

double roughnessPenalty(double variation, double reference, double weight) {
    if (!(reference > 0)) return 0.0;
    return weight * std::max(0.0, variation / reference - 1.0);
}

}  // namespace tfs
