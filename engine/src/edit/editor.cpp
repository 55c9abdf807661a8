// runEdit: the edit's energy (EditProblem) -> linear baseline -> genetic search (paper 4-6).
#include <algorithm>
#include <chrono>
#include <cmath>

#include "tfs/core/parallel.h"
#include "tfs/edit/edit.h"
#include "tfs/edit/edit_problem.h"
#include "tfs/tf/lut.h"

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

/// The paper's baseline: every weight combination of the distinct source TFs on a grid, the best
/// one kept (and its image, similarities and visibility shares, for the report).
LinearBaseline linearBaseline(EditProblem& problem, int requestedSteps, int threads,
                              long& evaluations) {
    TfEncoding& encoding = problem.encoding();
    const LutDomain& domain = problem.domain();
    const std::size_t n = problem.distinctTfs().size();
    const int steps = linearSteps(n, requestedSteps);
    long grid = 1;
    for (std::size_t k = 0; k < n; ++k) grid *= steps;
    std::vector<double> gridEnergy(grid);
    auto weightsOf = [&](long index) {
        std::vector<double> w(n);
        for (std::size_t k = 0; k < n; ++k, index /= steps)
            w[k] = double(index % steps) / (steps - 1);
        return w;
    };
    // In batches, one render pass each (EditProblem::evaluateBatch), spread over the workers.
    const long per = RayCache::kBatch;
    const long chunks = (grid + per - 1) / per;
    parallelFor(threads, threads, [&](int worker) {
        std::vector<Lut> luts(per);
        std::vector<const Lut*> batch;
        std::vector<VisibleWeights> visible;
        for (long c = worker; c < chunks; c += threads) {
            batch.clear();
            for (long i = c * per; i < std::min(grid, (c + 1) * per); ++i) {
                Lut& lut = luts[i - c * per];
                buildLut(encoding.linearTf(weightsOf(i)), domain, lut);
                batch.push_back(&lut);
            }
            const auto values = problem.evaluateBatch(batch, &visible);
            for (std::size_t k = 0; k < values.size(); ++k)
                gridEnergy[c * per + long(k)] = values[k].energy;
        }
    });
    evaluations = grid;
    LinearBaseline lin;
    lin.weights =
        weightsOf(std::min_element(gridEnergy.begin(), gridEnergy.end()) - gridEnergy.begin());
    lin.tf = encoding.linearTf(lin.weights);
    VisibleWeights visible;
    const auto value = problem.evaluate(buildLut(lin.tf, domain), 0, &lin.image, &visible);
    lin.energy = value.energy;
    lin.similarity = value.similarity;
    lin.visibilityShares = problem.visibilityShares(visible);
    return lin;
}

/// The genomes the search starts from besides random linear combinations: the best linear
/// combination, each source alone, the caller's warm starts, then each source's bands.
std::vector<std::vector<double>> searchSeeds(TfEncoding& encoding, std::size_t n,
                                             const LinearBaseline& lin, const EditRequest& req) {
    const auto population = std::size_t(req.optimizerSettings.population);
    std::vector<std::vector<double>> seeds{encoding.linearGenome(lin.weights)};
    auto alone = [&](std::size_t k) {
        std::vector<double> unit(n, 0.0);
        unit[k] = 1.0;
        return encoding.linearGenome(unit);
    };
    for (std::size_t k = 0; k < n && seeds.size() < 1 + n; ++k) seeds.push_back(alone(k));
    for (const auto& tf : req.warmStart)
        if (seeds.size() < population) seeds.push_back(encoding.encode(tf));
    // A source TF of several bands (skin and bone in one TF, or several widgets) holds several
    // features; an edit often keeps or drops one of them whole, which no scaling of the TF
    // reaches and mutation, one gene at a time, reaches slowly. So each band alone (and, with
    // more than two, the TF without it) starts too. Measured on the sample's delete of the skin
    // (skin and bone in one TF): energy 0.621 after its 30 generations, 0.650 without.
    for (std::size_t k = 0; k < n; ++k) {
        const std::vector<double> whole = alone(k);
        const auto bands = genomeBands(whole);
        for (const auto& band : bands) {
            if (seeds.size() + 2 > population / 2) break;
            std::vector<double> only(whole.size(), 0.0), without = whole;
            for (std::size_t g = band.first; g < band.second; ++g) {
                only[g] = whole[g];
                without[g] = 0.0;
            }
            seeds.push_back(std::move(only));
            // With two bands, one without the other is the other alone.
            if (bands.size() > 2) seeds.push_back(std::move(without));
        }
    }
    return seeds;
}

/// Scores the found TF once more, keeping its image and each term's parts for the report.
void scoreResult(EditProblem& problem, EditResult& result) {
    VisibleWeights visible;
    const auto value =
        problem.evaluate(buildLut(result.tf, problem.domain()), 0, &result.image, &visible);
    result.energy = value.energy;
    result.imageEnergy = value.image;
    result.visibilityEnergy = value.visibility;
    result.smoothness = value.smoothness;
    result.coherence = value.coherence;
    const auto shares = problem.visibilityShares(visible);
    for (std::size_t i = 0; i < value.similarity.size(); ++i) {
        result.terms[i].similarity = value.similarity[i];
        result.terms[i].presence = value.presence[i];
        result.terms[i].visibilityShare = shares[i];
    }
}

}  // namespace

EditResult runEdit(const PreparedVolume& volume, const EditRequest& req,
                   const ProgressCallback& onProgress) {
    return runEdit(volume, req, onProgress, {});
}

EditResult runEdit(const PreparedVolume& volume, const EditRequest& req,
                   const ProgressCallback& onProgress, const BestTfCallback& onBestTf) {
    return runEdit(volume, req, onProgress, onBestTf, nullptr);
}

EditResult runEdit(const PreparedVolume& volume, const EditRequest& req,
                   const ProgressCallback& onProgress, const BestTfCallback& onBestTf,
                   RayCacheStore* rayCaches) {
    const auto start = Clock::now();
    const int threads = resolveThreads(req.optimizerSettings.threads);
    EditProblem::Options options;
    options.rayCaches = rayCaches;
    EditProblem problem(volume, req, options);
    TfEncoding& encoding = problem.encoding();
    const std::size_t n = problem.distinctTfs().size();

    EditResult result;
    result.metric = problem.spec().name();
    result.cachedSamples = problem.cache().sampleCount();
    result.terms = problem.terms();
    result.sourceImages = problem.sourceImages();
    result.notes = problem.notes();
    std::vector<Lut> scratch(threads);
    result.linear = linearBaseline(problem, req.linearSteps, threads, result.linearEvaluations);

    // The genetic search, in the encoding widened to hold the best linear combination.
    encoding.adoptLinear(result.linear.weights);
    Problem search;
    search.bounds = encoding.bounds();
    search.seeds = searchSeeds(encoding, n, result.linear, req);
    search.sampleInitial = [&](std::mt19937_64& rng) {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<double> w(n);
        for (double& x : w) x = u(rng);
        return encoding.linearGenome(w);
    };
    search.energy = [&](std::span<const double> genome, int worker) {
        buildLut(encoding.decode(genome), problem.domain(), scratch[worker]);
        return problem.evaluate(scratch[worker]).energy;
    };
    // The search's candidates go through the ray cache kBatch at a time: a translucent
    // candidate streams the whole cache, so one pass for several is most of the saving.
    std::vector<std::vector<Lut>> batchLuts(threads, std::vector<Lut>(RayCache::kBatch));
    std::vector<std::vector<VisibleWeights>> batchVisible(threads);
    search.batch = RayCache::kBatch;
    search.energies = [&](std::span<const std::span<const double>> genomes, std::span<double> out,
                          int worker) {
        std::vector<const Lut*> batch;
        for (std::size_t i = 0; i < genomes.size(); ++i) {
            buildLut(encoding.decode(genomes[i]), problem.domain(), batchLuts[worker][i]);
            batch.push_back(&batchLuts[worker][i]);
        }
        const auto values = problem.evaluateBatch(batch, &batchVisible[worker]);
        for (std::size_t i = 0; i < values.size(); ++i) out[i] = values[i].energy;
    };
    OptimizerSettings settings = req.optimizerSettings;
    settings.threads = threads;
    auto optimizer = makeOptimizer(req.optimizer);
    result.optimizer = optimizer->name();
    ProgressCallback progress = onProgress;
    if (onBestTf)
        progress = [&](const Progress& p) {
            if (!p.best.empty()) onBestTf(encoding.decode(p.best));
            return onProgress ? onProgress(p) : true;
        };
    const auto searchStart = Clock::now();
    const Result found = optimizer->minimize(search, settings, progress);
    result.searchSeconds = since(searchStart);

    result.tf = encoding.decode(found.best);
    scoreResult(problem, result);
    result.generations = found.generations;
    result.evaluations = found.evaluations;
    result.bestPerGeneration = found.bestPerGeneration;
    result.meanPerGeneration = found.meanPerGeneration;
    result.stopReason = found.stopReason;
    result.genomeSize = encoding.size();
    result.seconds = since(start);
    return result;
}

}  // namespace tfs
