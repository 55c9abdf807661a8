#include "tfs/optimize/cmaes_optimizer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "tfs/optimize/evaluator.h"
#include "tfs/optimize/run_tracker.h"

namespace tfs {
namespace {

using Vec = std::vector<double>;

// Eigen-decomposition of the symmetric n x n row-major matrix `a` by cyclic Jacobi rotations:
// slow for large n, but robust and short, and CMA-ES needs it only every few generations.
// Returns eigenvalues; eigenvectors are the columns of `vectors`.
Vec symmetricEigen(Vec a, int n, Vec& vectors) {
    vectors.assign(static_cast<std::size_t>(n) * n, 0.0);
    for (int i = 0; i < n; ++i) vectors[i * n + i] = 1.0;
    for (int sweep = 0; sweep < 64; ++sweep) {
        double off = 0, diag = 0;
        for (int p = 0; p < n; ++p) {
            diag += a[p * n + p] * a[p * n + p];
            for (int q = p + 1; q < n; ++q) off += a[p * n + q] * a[p * n + q];
        }
        if (off <= 1e-30 * diag || off == 0) break;
        for (int p = 0; p < n; ++p) {
            for (int q = p + 1; q < n; ++q) {
                const double apq = a[p * n + q];
                if (apq == 0) continue;
                // Rotation angle that zeroes a[p][q]: t = tan(phi), cot(2 phi) = theta.
                const double theta = (a[q * n + q] - a[p * n + p]) / (2 * apq);
                const double t =
                    std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1));
                const double c = 1 / std::sqrt(t * t + 1), s = t * c;
                auto rotate = [&](double& x, double& y) {
                    const double xp = x, yq = y;
                    x = c * xp - s * yq;
                    y = s * xp + c * yq;
                };
                for (int k = 0; k < n; ++k) rotate(a[k * n + p], a[k * n + q]);
                for (int k = 0; k < n; ++k) rotate(a[p * n + k], a[q * n + k]);
                for (int k = 0; k < n; ++k) rotate(vectors[k * n + p], vectors[k * n + q]);
            }
        }
    }
    Vec values(n);
    for (int i = 0; i < n; ++i) values[i] = a[i * n + i];
    return values;
}

// Folds v back into [0, 1] as a mirror would: 1.2 -> 0.8, -0.3 -> 0.3.
double reflect(double v) {
    double t = std::fmod(std::abs(v), 2.0);
    if (t > 1.0) t = 2.0 - t;
    return std::clamp(t, 0.0, 1.0);
}

}  // namespace

Result CmaesOptimizer::minimize(const Problem& problem, const OptimizerSettings& settings,
                                const ProgressCallback& onProgress) {
    validateProblem(problem, settings);
    std::mt19937_64 rng(settings.seed);
    Evaluator evaluator(problem, settings.threads);
    RunTracker tracker(settings, onProgress, static_cast<int>(problem.seeds.size()));
    const Bounds& bounds = problem.bounds;

    std::vector<Vec> population = initialPopulation(problem, settings, rng);
    Vec energies = evaluator.evaluate(population);
    tracker.record(population, energies, evaluator.evaluations());

    std::vector<int> free;  // genes with a non-empty interval
    for (std::size_t i = 0; i < bounds.lower.size(); ++i) {
        if (bounds.upper[i] > bounds.lower[i]) free.push_back(static_cast<int>(i));
    }
    const int n = static_cast<int>(free.size());
    if (n == 0 && !tracker.done()) tracker.stopConverged("converged: every gene is pinned");
    auto toGenome = [&](const Vec& y) {
        Vec g = bounds.lower;
        for (int k = 0; k < n; ++k) {
            const int i = free[k];
            g[i] = std::clamp(bounds.lower[i] + y[k] * (bounds.upper[i] - bounds.lower[i]),
                              bounds.lower[i], bounds.upper[i]);
        }
        return g;
    };

    // Strategy parameters: the defaults of Hansen's tutorial (Table 1).
    const int lambda = settings.population, mu = lambda / 2;
    Vec w(mu);
    for (int i = 0; i < mu; ++i) w[i] = std::log(mu + 0.5) - std::log(i + 1.0);
    const double wSum = std::accumulate(w.begin(), w.end(), 0.0);
    double w2 = 0;
    for (double& wi : w) {
        wi /= wSum;
        w2 += wi * wi;
    }
    const double mueff = 1 / w2, dn = std::max(n, 1);
    const double cc = (4 + mueff / dn) / (dn + 4 + 2 * mueff / dn);
    const double cs = (mueff + 2) / (dn + mueff + 5);
    const double c1 = 2 / ((dn + 1.3) * (dn + 1.3) + mueff);
    const double cmu =
        std::min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / ((dn + 2) * (dn + 2) + mueff));
    const double damps = 1 + 2 * std::max(0.0, std::sqrt((mueff - 1) / (dn + 1)) - 1) + cs;
    const double chiN = std::sqrt(dn) * (1 - 1 / (4 * dn) + 1 / (21 * dn * dn));

    Vec mean(n);
    {
        const auto& best = tracker.best();
        for (int k = 0; k < n; ++k) {
            const int i = free[k];
            mean[k] = (best[i] - bounds.lower[i]) / (bounds.upper[i] - bounds.lower[i]);
        }
    }
    double sigma = 0.3;
    Vec C(static_cast<std::size_t>(n) * n, 0.0), B, D(n, 1.0), pc(n, 0.0), ps(n, 0.0);
    for (int i = 0; i < n; ++i) C[i * n + i] = 1.0;
    B = C;
    int eigenAge = 0;
    std::normal_distribution<double> gauss(0.0, 1.0);

    std::vector<Vec> ys(lambda, Vec(n));
    while (!tracker.done()) {
        for (int j = 0; j < lambda; ++j) {
            Vec z(n);
            for (double& zi : z) zi = gauss(rng);
            for (int r = 0; r < n; ++r) {
                double v = 0;
                for (int c = 0; c < n; ++c) v += B[r * n + c] * D[c] * z[c];
                ys[j][r] = reflect(mean[r] + sigma * v);
            }
            population[j] = toGenome(ys[j]);
        }
        energies = evaluator.evaluate(population);
        tracker.record(population, energies, evaluator.evaluations());
        if (tracker.done()) break;

        std::vector<int> order(lambda);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](int a, int b) { return energies[a] < energies[b]; });
        const Vec old = mean;
        std::fill(mean.begin(), mean.end(), 0.0);
        for (int i = 0; i < mu; ++i) {
            for (int r = 0; r < n; ++r) mean[r] += w[i] * ys[order[i]][r];
        }
        Vec step(n), whitened(n, 0.0);  // (m - m_old) / sigma and C^-1/2 of it
        for (int r = 0; r < n; ++r) step[r] = (mean[r] - old[r]) / sigma;
        for (int c = 0; c < n; ++c) {
            double proj = 0;
            for (int r = 0; r < n; ++r) proj += B[r * n + c] * step[r];
            proj /= D[c];
            for (int r = 0; r < n; ++r) whitened[r] += B[r * n + c] * proj;
        }
        double psNorm = 0;
        for (int r = 0; r < n; ++r) {
            ps[r] = (1 - cs) * ps[r] + std::sqrt(cs * (2 - cs) * mueff) * whitened[r];
            psNorm += ps[r] * ps[r];
        }
        psNorm = std::sqrt(psNorm);
        const int g = tracker.generation();
        const bool hsig =
            psNorm / std::sqrt(1 - std::pow(1 - cs, 2.0 * g)) / chiN < 1.4 + 2 / (dn + 1);
        for (int r = 0; r < n; ++r) {
            pc[r] = (1 - cc) * pc[r] + (hsig ? std::sqrt(cc * (2 - cc) * mueff) : 0) * step[r];
        }
        const double keep = 1 - c1 - cmu + (hsig ? 0 : c1 * cc * (2 - cc));
        for (int r = 0; r < n; ++r) {
            for (int c = 0; c <= r; ++c) {
                double rankMu = 0;
                for (int i = 0; i < mu; ++i) {
                    const Vec& y = ys[order[i]];
                    rankMu += w[i] * (y[r] - old[r]) * (y[c] - old[c]);
                }
                const double v =
                    keep * C[r * n + c] + c1 * pc[r] * pc[c] + cmu * rankMu / (sigma * sigma);
                C[r * n + c] = C[c * n + r] = v;
            }
        }
        // The search space is the unit cube: a step beyond it only gets reflected.
        sigma = std::min(1.0, sigma * std::exp((cs / damps) * (psNorm / chiN - 1)));
        if (++eigenAge > lambda / (c1 + cmu) / dn / 10) {
            eigenAge = 0;
            D = symmetricEigen(C, n, B);
            for (double& d : D) d = std::sqrt(std::max(d, 1e-20));
        }
        if (sigma * *std::max_element(D.begin(), D.end()) < 1e-12) {
            tracker.stopConverged("converged: CMA-ES step size collapsed");
        }
    }
    return tracker.finish(evaluator.evaluations());
}

}  // namespace tfs
