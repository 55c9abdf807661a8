// 2D genome: the maximum opacity of each Kniss widget, widgets fixed in place (paper Fig. 8).
#include <algorithm>

#include "tf_encoding_internal.h"
#include "tfs/core/error.h"

namespace tfs {

Encoding2D::Encoding2D(const std::vector<TransferFunction2D>& sources)
    : sourceCount_(sources.size()) {
    for (std::size_t k = 0; k < sources.size(); ++k)
        for (const auto& w : sources[k].widgets) {
            widgets_.push_back(w);
            sourceOf_.push_back(k);
        }
    if (widgets_.empty()) throw InputError("the source 2D TFs hold no widgets");
    bounds_.lower.assign(widgets_.size(), 0.0);
    bounds_.upper.assign(widgets_.size(), 1.0);
}

TransferFunction Encoding2D::decode(std::span<const double> genome) const {
    if (genome.size() != size()) throw Error("decode: genome has the wrong size");
    TransferFunction2D tf;
    tf.name = "tfstudio edit";
    tf.widgets = widgets_;
    for (std::size_t i = 0; i < widgets_.size(); ++i)
        tf.widgets[i].maxOpacity = std::clamp(genome[i], 0.0, 1.0);
    return tf;
}

std::vector<double> Encoding2D::linearGenome(std::span<const double> weights) const {
    if (weights.size() != sourceCount_) throw Error("linear: one weight per source needed");
    std::vector<double> genome(widgets_.size());
    for (std::size_t i = 0; i < widgets_.size(); ++i)
        genome[i] = std::clamp(weights[sourceOf_[i]] * widgets_[i].maxOpacity, 0.0, 1.0);
    return genome;
}

TransferFunction Encoding2D::linearTf(std::span<const double> weights) const {
    return decode(linearGenome(weights));
}

std::vector<double> Encoding2D::encode(const TransferFunction& tf) const {
    if (!std::holds_alternative<TransferFunction2D>(tf))
        throw InputError("cannot encode a 1D TF on a 2D genome");
    const auto& t = std::get<TransferFunction2D>(tf);
    if (t.widgets.size() != widgets_.size())
        throw InputError("a 2D TF with " + std::to_string(t.widgets.size()) +
                         " widgets does not fit a genome of " + std::to_string(widgets_.size()));
    std::vector<double> genome(widgets_.size());
    for (std::size_t i = 0; i < widgets_.size(); ++i)
        genome[i] = std::clamp(t.widgets[i].maxOpacity, 0.0, 1.0);
    return genome;
}

std::unique_ptr<TfEncoding> makeEncoding(const std::vector<TransferFunction>& sources) {
    if (sources.empty()) throw InputError("an edit needs at least one source TF");
    const bool twoD = is2D(sources.front());
    for (const auto& s : sources)
        if (is2D(s) != twoD) throw InputError("an edit's source TFs must all be 1D or all be 2D");
    if (twoD) {
        std::vector<TransferFunction2D> s2;
        for (const auto& s : sources) s2.push_back(std::get<TransferFunction2D>(s));
        return std::make_unique<Encoding2D>(s2);
    }
    std::vector<TransferFunction1D> s1;
    for (const auto& s : sources) s1.push_back(std::get<TransferFunction1D>(s));
    return std::make_unique<Encoding1D>(std::move(s1));
}

}  // namespace tfs
