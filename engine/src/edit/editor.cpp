// runEdit: source images -> energy -> linear baseline -> genetic search (paper sections 4-6).
#include <chrono>
#include <cmath>
#include <map>

#include "edit_internal.h"
#include "tfs/core/error.h"
#include "tfs/core/mask_ops.h"
#include "tfs/core/parallel.h"
#include "tfs/edit/edit.h"
#include "tfs/edit/energy.h"
#include "tfs/edit/tf_encoding.h"
#include "tfs/render/ray_cache.h"
#include "tfs/render/visibility.h"
#include "tfs/tf/lut.h"
#include "tfs/tf/tf_io.h"

namespace tfs {

const char* toString(EditOp op) {
    switch (op) {
        case EditOp::Fuse:
            return "fuse";
        case EditOp::Blend:
            return "blend";
        case EditOp::Delete:
            return "delete";
    }
    return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

bool sameView(const Camera& a, const Camera& b) {
    return a.azimuth == b.azimuth && a.elevation == b.elevation && a.roll == b.roll &&
           a.zoom == b.zoom && a.projection == b.projection && a.viewAngle == b.viewAngle;
}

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

// Source images are rendered through the same cache as every candidate, so a candidate equal to
// a source scores exactly 1.
Image sourceImage(const PreparedVolume& volume, const EditRequest& req, const RayCache& cache,
                  const EditSource& src, const LutDomain& domain, std::optional<Mask>& mask) {
    Lut lut = buildLut(src.tf, domain);
    if (src.camera && !sameView(*src.camera, req.camera)) {
        // Paper 4.6: carry the feature selected on the source's view into the common view by
        // keeping only the classification cells visible inside its mask there.
        const auto contribution =
            visibleContribution(volume, lut, *src.camera, req.render, mask ? &*mask : nullptr);
        lut = restrictToVisible(lut, contribution);
        mask.reset();  // the re-rendered image shows the feature alone
    }
    return cache.render(lut);
}

int linearSteps(std::size_t sources, int requested) {
    if (requested > 1) return requested;
    switch (sources) {
        case 1:
            return 21;
        case 2:
            return 11;
        case 3:
            return 6;
        case 4:
            return 5;
        default:
            return 3;
    }
}

}  // namespace

EditResult runEdit(const PreparedVolume& volume, const EditRequest& req,
                   const ProgressCallback& onProgress) {
    return runEdit(volume, req, onProgress, {});
}

EditResult runEdit(const PreparedVolume& volume, const EditRequest& req,
                   const ProgressCallback& onProgress, const BestTfCallback& onBestTf) {
    const auto start = Clock::now();
    edit_detail::validateRequest(req);
    const int threads = resolveThreads(req.optimizerSettings.threads);

    DistinctTfs distinct;
    for (const auto& op : req.operations)
        for (const auto& s : op.sources) distinct.add(s.tf);
    auto encoding = makeEncoding(distinct.tfs);
    const bool twoD = is2D(distinct.tfs.front());
    const LutDomain domain = volume.lutDomain(req.render, twoD);

    // Only cells some candidate can make visible are cached: the sources' and the genome's
    // upper bounds' supports (the linear seed only widens bounds where sources are non-zero).
    std::vector<Lut> supportLuts;
    for (const auto& tf : distinct.tfs) supportLuts.push_back(buildLut(tf, domain));
    supportLuts.push_back(buildLut(encoding->decode(encoding->bounds().upper), domain));
    const auto support = opacitySupport(supportLuts);
    const RayCache cache(volume, req.camera, req.render, domain, &support);

    std::shared_ptr<const SimilarityMetric> metric = makeMetric(req.metric, req.metricOptions);
    EditResult result;
    result.metric = metric->name();
    result.cachedSamples = cache.sampleCount();
    std::vector<std::unique_ptr<PreparedSource>> prepared;
    std::vector<EnergyTerm> terms;
    auto addTerm = [&](std::size_t op, std::size_t si, const EditSource& src, const Image& image,
                       const Mask* mask, std::string role, double c, double t) {
        auto p = metric->prepareSource(image, mask);
        if (!p->scorable())
            throw InputError(std::string(toString(req.operations[op].op)) + " source " +
                             std::to_string(si + 1) + " (" + src.label + "), " + role +
                             " region: " + p->problem());
        prepared.push_back(std::move(p));
        terms.push_back({prepared.size() - 1, c, t});
        TermReport r;
        r.operation = op;
        r.source = si;
        r.label = src.label;
        r.role = std::move(role);
        r.coefficient = c;
        r.target = t;
        result.terms.push_back(std::move(r));
        result.sourceImages.push_back(image);
    };
    for (std::size_t o = 0; o < req.operations.size(); ++o) {
        const auto& op = req.operations[o];
        for (std::size_t s = 0; s < op.sources.size(); ++s) {
            const EditSource& src = op.sources[s];
            std::optional<Mask> mask = src.mask;
            const Image image = sourceImage(volume, req, cache, src, domain, mask);
            const Mask* m = mask ? &*mask : nullptr;
            switch (op.op) {
                case EditOp::Fuse:
                    addTerm(o, s, src, image, m, "vote", src.weight,
                            src.target.value_or(src.weight));
                    break;
                case EditOp::Blend:
                    addTerm(o, s, src, image, m, "alpha", src.weight,
                            src.target.value_or(src.weight));
                    break;
                case EditOp::Delete:
                    if (!m)
                        throw InputError("delete of " + src.label +
                                         ": the removed feature is not visible from the "
                                         "target camera");
                    addTerm(o, s, src, image, m, "remove", 1.0, 0.0);
                    {
                        const Mask keep = invertMask(*m);
                        addTerm(o, s, src, image, &keep, "keep", 1.0, 1.0);
                    }
                    break;
            }
        }
    }
    const EditEnergy energy(metric, std::move(prepared), terms);
    edit_detail::reportReachability(energy, result, req.render);

    // Coherence with a reference TF, measured on the classification grid's opacities.
    std::vector<float> reference;
    if (req.coherenceWeight > 0.0 && req.coherenceTo) {
        const Lut ref = buildLut(*req.coherenceTo, domain);
        for (const auto& c : ref.rgba) reference.push_back(c[3]);
    }
    auto coherence = [&](const Lut& lut) {
        if (reference.empty()) return 0.0;
        double sum = 0;
        for (std::size_t i = 0; i < reference.size(); ++i)
            sum += std::fabs(double(lut.rgba[i][3]) - reference[i]);
        return req.coherenceWeight * sum / double(reference.size());
    };

    // Linear baseline on a weight grid over the distinct source TFs.
    const std::size_t n = distinct.tfs.size();
    const int steps = linearSteps(n, req.linearSteps);
    long grid = 1;
    for (std::size_t k = 0; k < n; ++k) grid *= steps;
    std::vector<double> gridEnergy(grid);
    std::vector<Lut> scratch(threads);
    auto weightsOf = [&](long index) {
        std::vector<double> w(n);
        for (std::size_t k = 0; k < n; ++k, index /= steps)
            w[k] = double(index % steps) / (steps - 1);
        return w;
    };
    parallelFor(threads, threads, [&](int worker) {
        for (long i = worker; i < grid; i += threads) {
            buildLut(encoding->linearTf(weightsOf(i)), domain, scratch[worker]);
            gridEnergy[i] = energy.evaluate(cache.render(scratch[worker], 1)).energy +
                            coherence(scratch[worker]);
        }
    });
    const long bestIndex =
        std::min_element(gridEnergy.begin(), gridEnergy.end()) - gridEnergy.begin();
    result.linearEvaluations = grid;
    LinearBaseline& lin = result.linear;
    lin.weights = weightsOf(bestIndex);
    lin.tf = encoding->linearTf(lin.weights);
    const Lut linLut = buildLut(lin.tf, domain);
    lin.image = cache.render(linLut);
    const auto linValue = energy.evaluate(lin.image);
    lin.energy = linValue.energy + coherence(linLut);
    lin.similarity = linValue.similarity;

    // The genetic search, seeded with the best linear combination and each source alone.
    encoding->adoptLinear(lin.weights);
    Problem problem;
    problem.bounds = encoding->bounds();
    problem.seeds.push_back(encoding->linearGenome(lin.weights));
    for (std::size_t k = 0; k < n && problem.seeds.size() < 1 + n; ++k) {
        std::vector<double> unit(n, 0.0);
        unit[k] = 1.0;
        problem.seeds.push_back(encoding->linearGenome(unit));
    }
    for (const auto& tf : req.warmStart)
        if (problem.seeds.size() < std::size_t(req.optimizerSettings.population))
            problem.seeds.push_back(encoding->encode(tf));
    problem.sampleInitial = [&](std::mt19937_64& rng) {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<double> w(n);
        for (double& x : w) x = u(rng);
        return encoding->linearGenome(w);
    };
    problem.energy = [&](std::span<const double> genome, int worker) {
        buildLut(encoding->decode(genome), domain, scratch[worker]);
        return energy.evaluate(cache.render(scratch[worker], 1)).energy +
               coherence(scratch[worker]);
    };
    OptimizerSettings settings = req.optimizerSettings;
    settings.threads = threads;
    auto optimizer = makeOptimizer(req.optimizer);
    result.optimizer = optimizer->name();
    const auto searchStart = Clock::now();
    ProgressCallback progress = onProgress;
    if (onBestTf)
        progress = [&](const Progress& p) {
            if (!p.best.empty()) onBestTf(encoding->decode(p.best));
            return onProgress ? onProgress(p) : true;
        };
    const Result found = optimizer->minimize(problem, settings, progress);
    result.searchSeconds = since(searchStart);

    result.tf = encoding->decode(found.best);
    const Lut finalLut = buildLut(result.tf, domain);
    result.image = cache.render(finalLut);
    const auto value = energy.evaluate(result.image);
    result.coherence = coherence(finalLut);
    result.energy = value.energy + result.coherence;
    for (std::size_t i = 0; i < value.similarity.size(); ++i)
        result.terms[i].similarity = value.similarity[i];
    result.generations = found.generations;
    result.evaluations = found.evaluations;
    result.bestPerGeneration = found.bestPerGeneration;
    result.meanPerGeneration = found.meanPerGeneration;
    result.stopReason = found.stopReason;
    result.genomeSize = encoding->size();
    result.seconds = since(start);
    return result;
}

}  // namespace tfs
