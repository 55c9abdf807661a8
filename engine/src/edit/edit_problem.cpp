// EditProblem: sources -> prepared sources and terms -> visibility normalisation (paper 4, and
// the object-space term of energy.h).
#include "tfs/edit/edit_problem.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "edit_internal.h"
#include "tfs/core/error.h"
#include "tfs/core/mask_ops.h"
#include "tfs/tf/lut.h"
#include "tfs/tf/tf_io.h"

namespace tfs {
namespace {

bool sameView(const Camera& a, const Camera& b) { return a == b; }

// The distinct source TFs (a TF used by several operations is one weight of the linear search).
struct DistinctTfs {
    std::vector<TransferFunction> tfs;
    std::map<std::string, std::size_t> index;
    std::size_t add(const TransferFunction& tf) {
        const auto key = serializeTransferFunction(tf);
        const auto [it, fresh] = index.emplace(key, tfs.size());
        if (fresh) tfs.push_back(tf);
        return it->second;
    }
};

bool sameLut(const Lut& a, const Lut& b) { return a.rgba == b.rgba; }

}  // namespace

struct EditProblem::Impl {
    EnergySpec spec;
    EditRequest request;
    DistinctTfs distinct;
    std::unique_ptr<TfEncoding> encoding;
    LutDomain domain;
    std::shared_ptr<const RayCache> cache;
    std::unique_ptr<EditEnergy> energy;
    std::vector<TermReport> terms;
    std::vector<Image> sourceImages;
    std::vector<int> columns;  ///< per term
    std::vector<std::optional<Mask>> regions;
    /// Per term, where its share is measured: its mask, else where its own image shows it.
    std::vector<std::optional<Mask>> shareRegions;
    VisibilityAttribution attribution;
    double roughnessReference = 0;
    std::vector<float> coherenceReference;
    std::vector<std::string> notes;
};

EditProblem::EditProblem(const PreparedVolume& volume, const EditRequest& request)
    : EditProblem(volume, request, Options{}) {}

EditProblem::EditProblem(const PreparedVolume& volume, const EditRequest& req, Options options)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    edit_detail::validateRequest(req);
    m.spec = parseEnergy(req.metric);
    m.request = req;
    for (const auto& op : req.operations)
        for (const auto& s : op.sources) m.distinct.add(s.tf);
    m.encoding = makeEncoding(m.distinct.tfs);
    const bool twoD = is2D(m.distinct.tfs.front());
    m.domain = volume.lutDomain(req.render, twoD);

    // Only cells some candidate can make visible are cached: the sources' and the genome's
    // upper bounds' supports (the linear seed only widens bounds where sources are non-zero).
    std::vector<Lut> distinctLuts;
    for (const auto& tf : m.distinct.tfs) distinctLuts.push_back(buildLut(tf, m.domain));
    for (const Lut& l : distinctLuts) m.roughnessReference += opacityVariation(l);
    std::vector<std::uint8_t> support;
    if (options.restrictToGenome) {
        std::vector<Lut> supportLuts = distinctLuts;
        supportLuts.push_back(buildLut(m.encoding->decode(m.encoding->bounds().upper), m.domain));
        support = opacitySupport(supportLuts);
    }
    const std::vector<std::uint8_t>* cached = options.restrictToGenome ? &support : nullptr;
    m.cache =
        options.rayCaches
            ? options.rayCaches->get(volume, req.camera, req.render, m.domain, cached)
            : std::make_shared<const RayCache>(volume, req.camera, req.render, m.domain, cached);

    // Source images are rendered through the same cache as every candidate, so a candidate
    // equal to a source scores exactly 1. Each fuse/blend source's LUT (restricted to its
    // feature when it was selected on another view, paper 4.6) is one attribution column.
    MetricOptions metricOptions = req.metricOptions;
    for (int q = 0; q < 3; ++q)
        metricOptions.background[q] = static_cast<std::uint8_t>(
            std::lround(std::clamp(req.render.background[q], 0.f, 1.f) * 255));
    std::shared_ptr<const SimilarityMetric> metric = makeMetric(m.spec.metric, metricOptions);
    std::vector<Lut> columnLuts;
    std::vector<std::unique_ptr<PreparedSource>> prepared;
    std::vector<EnergyTerm> energyTerms;
    std::vector<double> opWeightSum(req.operations.size(), 0.0);
    auto addTerm = [&](std::size_t op, std::size_t si, const EditSource& src, const Image& image,
                       const Mask* mask, std::string role, double c, double t, int column) {
        auto p = metric->prepareSource(image, mask);
        if (!p->scorable())
            throw InputError(std::string(toString(req.operations[op].op)) + " source " +
                             std::to_string(si + 1) + " (" + src.label + "), " + role +
                             " region: " + p->problem());
        prepared.push_back(std::move(p));
        energyTerms.push_back({prepared.size() - 1, c, t});
        TermReport r;
        r.operation = op;
        r.source = si;
        r.label = src.label;
        r.role = std::move(role);
        r.coefficient = c;
        r.target = t;
        m.terms.push_back(std::move(r));
        m.sourceImages.push_back(image);
        m.columns.push_back(column);
        m.regions.push_back(mask ? std::optional<Mask>(*mask) : std::nullopt);
    };
    for (std::size_t o = 0; o < req.operations.size(); ++o) {
        const auto& op = req.operations[o];
        for (std::size_t s = 0; s < op.sources.size(); ++s) {
            const EditSource& src = op.sources[s];
            std::optional<Mask> mask = src.mask;
            Lut lut = buildLut(src.tf, m.domain);
            if (src.camera && !sameView(*src.camera, req.camera)) {
                // Carry the feature selected on the source's view into the common view by
                // keeping only the classification cells visible inside its mask there.
                const auto contribution = visibleContribution(volume, lut, *src.camera, req.render,
                                                              mask ? &*mask : nullptr);
                lut = restrictToVisible(lut, contribution);
                mask.reset();  // the re-rendered image shows the feature alone
            }
            const Image image = m.cache->render(lut);
            const Mask* mk = mask ? &*mask : nullptr;
            int column = -1;
            if (op.op != EditOp::Delete) {
                for (std::size_t c = 0; c < columnLuts.size() && column < 0; ++c)
                    if (sameLut(columnLuts[c], lut)) column = static_cast<int>(c);
                if (column < 0) {
                    column = static_cast<int>(columnLuts.size());
                    columnLuts.push_back(lut);
                }
                opWeightSum[o] += src.weight;
            }
            switch (op.op) {
                case EditOp::Fuse:
                    addTerm(o, s, src, image, mk, "vote", src.weight,
                            src.target.value_or(src.weight), column);
                    break;
                case EditOp::Blend:
                    addTerm(o, s, src, image, mk, "alpha", src.weight,
                            src.target.value_or(src.weight), column);
                    break;
                case EditOp::Delete:
                    if (!mk)
                        throw InputError("delete of " + src.label +
                                         ": the removed feature is not visible from the "
                                         "target camera");
                    addTerm(o, s, src, image, mk, "remove", 1.0, 0.0, -1);
                    {
                        const Mask keep = invertMask(*mk);
                        addTerm(o, s, src, image, &keep, "keep", 1.0, 1.0, -1);
                    }
                    break;
            }
        }
    }

    // The visibility term: each column's weight in every source image, then per term its own
    // (high) against the most any other column's image shows of it (low).
    std::vector<VisibilityTerm> visibility;
    if (!columnLuts.empty() && int(columnLuts.size()) <= RayCache::kMaxVisibilitySources) {
        m.attribution = makeAttribution(columnLuts);
        std::vector<VisibleWeights> columnImages(columnLuts.size());
        for (std::size_t c = 0; c < columnLuts.size(); ++c)
            (void)m.cache->render(columnLuts[c], 0, m.attribution, columnImages[c]);
        // A feature's share of the screen is measured where it is: a small core behind a large
        // shell can never hold a quarter of the whole image's opacity, but it can of its own
        // silhouette.
        m.shareRegions = m.regions;
        for (std::size_t t = 0; t < m.terms.size(); ++t) {
            if (m.columns[t] < 0 || m.shareRegions[t]) continue;
            const VisibleWeights& own = columnImages[m.columns[t]];
            Mask footprint(own.width, own.height);
            const std::size_t stride = std::size_t(own.sources) + 1;
            for (std::size_t p = 0; p < footprint.values.size(); ++p)
                footprint.values[p] = own.values[p * stride + m.columns[t]] > 0.05f ? 255 : 0;
            if (footprint.count() > 0) m.shareRegions[t] = std::move(footprint);
        }
        for (std::size_t t = 0; t < m.terms.size(); ++t) {
            // Blends are judged by their progress on screen instead (below).
            if (m.columns[t] < 0 || req.operations[m.terms[t].operation].op != EditOp::Fuse)
                continue;
            const double weight = m.terms[t].coefficient;
            const double sum = opWeightSum[m.terms[t].operation];
            if (!(weight > 0) || !(sum > 0)) continue;
            VisibilityTerm v;
            v.term = t;
            v.column = m.columns[t];
            v.region = m.regions[t];
            const Mask* region = v.region ? &*v.region : nullptr;
            v.high = columnImages[v.column].sum(v.column, region);
            v.low = 0;
            for (std::size_t c = 0; c < columnImages.size(); ++c)
                if (int(c) != v.column)
                    v.low = std::max(v.low, columnImages[c].sum(v.column, region));
            v.share = weight / sum;
            v.coefficient = weight;
            // Too little of the source's own material reaches the screen for its presence to be
            // told apart from the others': the term would only add noise.
            if (v.high - v.low > 0.02 * v.high && v.high > 0) visibility.push_back(std::move(v));
        }
    } else if (int(columnLuts.size()) > RayCache::kMaxVisibilitySources) {
        m.notes.push_back("visibility term off: more than " +
                          std::to_string(RayCache::kMaxVisibilitySources) + " source TFs");
    }
    std::vector<BlendProgressTerm> progress;
    for (std::size_t o = 0; o < req.operations.size(); ++o) {
        if (req.operations[o].op != EditOp::Blend) continue;
        std::vector<std::size_t> pair;
        for (std::size_t t = 0; t < m.terms.size(); ++t)
            if (m.terms[t].operation == o) pair.push_back(t);
        const double a = m.terms[pair[0]].coefficient, b = m.terms[pair[1]].coefficient;
        if (!(a + b > 0)) continue;
        // The region: where either source's feature was selected (the whole image when one of
        // them is whole).
        std::optional<Mask> region;
        if (m.regions[pair[0]] && m.regions[pair[1]]) {
            region = *m.regions[pair[0]];
            for (std::size_t i = 0; i < region->values.size(); ++i)
                region->values[i] = region->values[i] || m.regions[pair[1]]->values[i] ? 255 : 0;
        }
        if (auto t = makeBlendProgress(pair[0], pair[1], m.sourceImages[pair[0]],
                                       m.sourceImages[pair[1]], region ? &*region : nullptr,
                                       b / (a + b)))
            progress.push_back(std::move(*t));
    }
    m.energy = std::make_unique<EditEnergy>(
        metric, std::move(prepared), energyTerms, std::move(visibility),
        m.spec.visibility ? kVisibilityWeight : 0.0, std::move(progress));
    edit_detail::reportReachability(*m.energy, m.terms, m.sourceImages, req.render);

    if (req.coherenceWeight > 0.0 && req.coherenceTo) {
        const Lut ref = buildLut(*req.coherenceTo, m.domain);
        for (const auto& c : ref.rgba) m.coherenceReference.push_back(c[3]);
    }
}

EditProblem::~EditProblem() = default;

EditProblem::Evaluation EditProblem::evaluate(const Lut& lut, int threads, Image* imageOut,
                                              VisibleWeights* visibleOut) const {
    const Impl& m = *impl_;
    VisibleWeights local;
    VisibleWeights& visible = visibleOut ? *visibleOut : local;
    // Visibility costs render time: measured only when the energy uses it or it is asked for.
    const bool measure = !m.attribution.empty() && (m.spec.visibility || visibleOut);
    Image image = measure ? m.cache->render(lut, threads, m.attribution, visible)
                          : m.cache->render(lut, threads);
    Evaluation e = score(lut, image, measure ? &visible : nullptr);
    if (imageOut) *imageOut = std::move(image);
    return e;
}

std::vector<EditProblem::Evaluation> EditProblem::evaluateBatch(
    std::span<const Lut* const> luts, std::vector<VisibleWeights>* scratch) const {
    const Impl& m = *impl_;
    const bool measure = !m.attribution.empty() && m.spec.visibility;
    std::vector<VisibleWeights> local;
    std::vector<VisibleWeights>& visible = scratch ? *scratch : local;
    const VisibilityAttribution none;
    const auto images = m.cache->renderBatch(luts, 1, measure ? m.attribution : none, &visible);
    std::vector<Evaluation> out;
    out.reserve(luts.size());
    for (std::size_t i = 0; i < luts.size(); ++i)
        out.push_back(score(*luts[i], images[i], measure ? &visible[i] : nullptr));
    return out;
}

EditProblem::Evaluation EditProblem::score(const Lut& lut, const Image& image,
                                           const VisibleWeights* visible) const {
    const Impl& m = *impl_;
    const auto value = m.energy->evaluate(image, visible);
    Evaluation e;
    e.image = value.image;
    e.visibility = value.visibility;
    e.similarity = value.similarity;
    e.presence = value.presence;
    if (m.spec.smooth) e.smoothness = roughnessPenalty(opacityVariation(lut), m.roughnessReference);
    if (!m.coherenceReference.empty()) {
        double sum = 0;
        for (std::size_t i = 0; i < m.coherenceReference.size(); ++i)
            sum += std::fabs(double(lut.rgba[i][3]) - m.coherenceReference[i]);
        e.coherence = m.request.coherenceWeight * sum / double(m.coherenceReference.size());
    }
    e.energy = e.image + e.visibility + e.smoothness + e.coherence;
    return e;
}

EditProblem::Evaluation EditProblem::evaluateImage(const Image& image) const {
    const auto value = impl_->energy->evaluate(image, nullptr);
    Evaluation e;
    e.image = e.energy = value.image;
    e.similarity = value.similarity;
    e.presence = value.presence;
    return e;
}

std::vector<double> EditProblem::visibilityShares(const VisibleWeights& visible) const {
    const Impl& m = *impl_;
    std::vector<double> out(m.terms.size(), -1.0);
    if (m.attribution.empty() || visible.sources != m.attribution.sources) return out;
    for (std::size_t t = 0; t < m.terms.size(); ++t) {
        if (m.columns[t] < 0) continue;
        const auto& region = m.shareRegions.empty() ? m.regions[t] : m.shareRegions[t];
        const auto shares = visible.shares(region ? &*region : nullptr);
        out[t] = shares[m.columns[t]];
    }
    return out;
}

const EnergySpec& EditProblem::spec() const { return impl_->spec; }
const EditEnergy& EditProblem::energy() const { return *impl_->energy; }
const RayCache& EditProblem::cache() const { return *impl_->cache; }
const LutDomain& EditProblem::domain() const { return impl_->domain; }
TfEncoding& EditProblem::encoding() { return *impl_->encoding; }
const std::vector<TransferFunction>& EditProblem::distinctTfs() const {
    return impl_->distinct.tfs;
}
const std::vector<TermReport>& EditProblem::terms() const { return impl_->terms; }
const std::vector<Image>& EditProblem::sourceImages() const { return impl_->sourceImages; }
int EditProblem::column(std::size_t term) const { return impl_->columns.at(term); }
const VisibilityAttribution& EditProblem::attribution() const { return impl_->attribution; }
const std::vector<std::string>& EditProblem::notes() const { return impl_->notes; }

}  // namespace tfs
