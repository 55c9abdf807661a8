// Even pacing. Rendering the path is cheap next to solving it (a render is ~0.1 s, a GA frame
// ~10 s), so a similarity segment is re-timed along the TF path through its solved frames rather
// than by solving new targets: the frames stay on the path the GA found, only their spacing
// changes.
#include "tfs/timeline/pacing.h"

#include <algorithm>
#include <array>
#include <map>
#include <utility>

#include "tfs/core/error.h"
#include "tfs/edit/energy.h"
#include "tfs/similarity/metric.h"
#include "tfs/timeline/interpolate.h"
#include "tfs/timeline/sequence_metrics.h"
#include "tfs/timeline/transport.h"

namespace tfs::timeline {

const char* toString(Pace pace) { return pace == Pace::Even ? "even" : "alpha"; }

Pace parsePace(const std::string& name, const std::string& what) {
    if (name == "alpha") return Pace::Alpha;
    if (name == "even") return Pace::Even;
    throw InputError(what, "unknown pace '" + name + "' (expected alpha or even)");
}

std::vector<double> equalChangePositions(const std::vector<double>& positions,
                                         const std::vector<double>& steps,
                                         const std::vector<double>& fractions) {
    if (positions.size() < 2 || steps.size() + 1 != positions.size())
        throw Error("equalChangePositions: need n >= 2 positions and n - 1 steps");
    if (positions.front() != 0.0 || positions.back() != 1.0)
        throw Error("equalChangePositions: positions must run from 0 to 1");
    std::vector<double> cumulative{0.0};
    for (std::size_t j = 0; j < steps.size(); ++j) {
        if (!(positions[j + 1] > positions[j]))
            throw Error("equalChangePositions: positions must ascend");
        if (!(steps[j] >= 0)) throw Error("equalChangePositions: negative step");
        cumulative.push_back(cumulative.back() + steps[j]);
    }
    const double total = cumulative.back();
    std::vector<double> out;
    for (double f : fractions) {
        f = std::clamp(f, 0.0, 1.0);
        if (!(total > 0)) {
            out.push_back(f);
            continue;
        }
        const double target = f * total;
        double u = 1.0;
        for (std::size_t j = 0; j < steps.size(); ++j) {
            if (cumulative[j] >= target) {
                u = positions[j];
                break;
            }
            if (cumulative[j + 1] >= target) {
                const double t = (target - cumulative[j]) / steps[j];
                u = positions[j] + t * (positions[j + 1] - positions[j]);
                break;
            }
        }
        out.push_back(u);
    }
    return out;
}

TransferFunction tfAt(const TweenPath& path, double u) {
    const auto& k = path.knots;
    if (k.empty() || k.size() != path.tfs.size()) throw Error("tfAt: knots and TFs differ");
    if (u <= k.front()) return path.tfs.front();
    if (u >= k.back()) return path.tfs.back();
    std::size_t i = static_cast<std::size_t>(std::upper_bound(k.begin(), k.end(), u) - k.begin());
    --i;  // k[i] <= u < k[i + 1]
    if (u == k[i] || !(k[i + 1] > k[i])) return path.tfs[i];
    const double f = (u - k[i]) / (k[i + 1] - k[i]);
    return path.transport ? transport(path.tfs[i], path.tfs[i + 1], f)
                          : lerp(path.tfs[i], path.tfs[i + 1], f);
}

namespace {

// A multiplicative correction of the measured change inside [lo, hi]: what re-measuring the
// chosen frames found against what the fine samples summed to.
struct Correction {
    double lo, hi, factor;
};

}  // namespace

PacingReport paceSegment(const PreparedVolume& volume, const Keyframe& p1, const Keyframe& p2,
                         const Segment& segment, const Camera& camera, const RenderSettings& render,
                         bool mappedTargets, SegmentTween& tween, const PacingOptions& options) {
    PacingReport report;
    const int n = segment.frames;
    TweenPath path;
    path.c1 = p1.camera.value_or(camera);
    path.c2 = p2.camera.value_or(camera);
    const bool similarity = segment.method == TweenMethod::Similarity;
    path.transport = segment.method == TweenMethod::OptimalTransport;
    path.knots.push_back(0.0);
    path.tfs.push_back(similarity ? blendForm(p1, p2, false) : p1.tf);
    if (similarity)
        for (const Frame& f : tween.inBetweens)
            if (f.alpha > path.knots.back() && f.alpha < 1.0) {
                path.knots.push_back(f.alpha);
                path.tfs.push_back(f.tf);
            }
    path.knots.push_back(1.0);
    path.tfs.push_back(similarity ? blendForm(p1, p2, true) : p2.tf);

    std::map<double, Image> samples;
    auto imageAt = [&](double u) -> const Image& {
        auto it = samples.lower_bound(u - 1e-9);
        if (it != samples.end() && it->first <= u + 1e-9) return it->second;
        ++report.renders;
        return samples
            .emplace(u, tfs::render(volume, tfAt(path, u), lerp(path.c1, path.c2, u), render))
            .first->second;
    };
    // Every refinement pass re-measures the same neighbouring samples: measure each pair once.
    std::map<std::pair<double, double>, double> changes;
    auto changeBetween = [&](double a, double b) {
        auto [it, fresh] = changes.try_emplace({a, b}, 0.0);
        if (fresh) it->second = meanLabDifference(imageAt(a), imageAt(b));
        return it->second;
    };
    auto stepsAlong = [&](const std::vector<double>& ps) {
        std::vector<double> d;
        for (std::size_t i = 0; i + 1 < ps.size(); ++i)
            d.push_back(changeBetween(ps[i], ps[i + 1]));
        return d;
    };
    // The frames as solved are samples of the path already.
    std::vector<double> solved{0.0};
    for (const Frame& f : tween.inBetweens) {
        samples.emplace(f.alpha, f.image);
        solved.push_back(f.alpha);
    }
    solved.push_back(1.0);
    report.before = coefficientOfVariation(stepsAlong(solved));
    if (n < 2) {
        report.positions = solved;
        return report;
    }

    const int m = std::max(1, options.samplesPerStep) * n;
    for (int j = 0; j <= m; ++j) imageAt(static_cast<double>(j) / m);
    std::vector<double> fractions;
    for (int i = 0; i <= n; ++i) fractions.push_back(ease(segment.easing, double(i) / n));

    // Monotone samples: walking the path, a sample is kept when S to p1 has not risen and S to
    // p2 not fallen beyond the tolerance against the opening keyframe and every sample kept
    // before it, and would not make the step into the closing keyframe do so. Chosen frames snap to
    // kept samples, so any two in order are monotone.
    std::vector<double> admissible;
    auto findAdmissible = [&] {
        admissible.clear();
        if (options.metric.empty()) return;
        // The image metric of the energy: monotone in what S measures on screen.
        const auto metric = makeMetric(parseEnergy(options.metric).metric);
        const auto k1 = metric->prepareSource(imageAt(0.0), nullptr);
        const auto k2 = metric->prepareSource(imageAt(1.0), nullptr);
        if (!k1->scorable() || !k2->scorable()) return;
        auto scores = [&](const Image& img) {
            const auto t = metric->prepareTarget(img);
            return std::array<double, 2>{metric->score(*k1, *t), metric->score(*k2, *t)};
        };
        const double tol = options.monotoneTolerance;
        const auto end = scores(imageAt(1.0)), start = scores(imageAt(0.0));
        double min1 = start[0], max2 = start[1];
        for (const auto& [u, img] : samples) {
            const auto s12 = u == 0.0 || u >= 1.0 ? std::array<double, 2>{} : scores(img);
            const bool keep = u == 0.0 || u >= 1.0 ||
                              (s12[0] <= min1 + tol && s12[1] >= max2 - tol &&
                               s12[0] >= end[0] - tol && s12[1] <= end[1] + tol);
            if (!keep) continue;
            admissible.push_back(u);
            if (u > 0.0 && u < 1.0) {
                min1 = std::min(min1, s12[0]);
                max2 = std::max(max2, s12[1]);
            }
        }
    };
    auto snap = [&](std::vector<double>& chosen) {
        if (admissible.size() < 2) return;
        for (std::size_t i = 1; i + 1 < chosen.size(); ++i) {
            auto it = std::lower_bound(admissible.begin(), admissible.end(), chosen[i]);
            double best = it == admissible.end() ? admissible.back() : *it;
            if (it != admissible.begin() && chosen[i] - *(it - 1) < best - chosen[i])
                best = *(it - 1);
            chosen[i] = best;
        }
    };
    findAdmissible();
    std::vector<Correction> corrections;
    // The frames as solved compete too (when monotone), so pacing never makes a segment less
    // even than it was.
    std::vector<double> best;
    double bestCv = 0;
    std::vector<double> snapped = solved;
    snap(snapped);
    if (snapped == solved) {
        best = solved;
        bestCv = report.before;
    }
    auto factorAt = [&](double mid) {
        double f = 1.0;
        for (const Correction& c : corrections)
            if (mid > c.lo && mid < c.hi) f *= c.factor;
        return f;
    };
    for (int pass = 0; pass <= std::max(0, options.refinements); ++pass) {
        std::vector<double> positions, steps;
        for (const auto& s : samples) positions.push_back(s.first);
        positions.front() = 0.0;
        positions.back() = 1.0;
        for (std::size_t j = 0; j + 1 < positions.size(); ++j)
            steps.push_back(changeBetween(positions[j], positions[j + 1]) *
                            factorAt(0.5 * (positions[j] + positions[j + 1])));
        std::vector<double> chosen = equalChangePositions(positions, steps, fractions);
        chosen.front() = 0.0;
        chosen.back() = 1.0;
        snap(chosen);
        const std::vector<double> actual = stepsAlong(chosen);  // renders the chosen frames
        const double cv = coefficientOfVariation(actual);
        if (best.empty() || cv < bestCv) {
            best = chosen;
            bestCv = cv;
        }
        if (cv < options.goal) break;
        // Make the corrected change inside each chosen step equal what was measured across it.
        for (std::size_t i = 0; i + 1 < chosen.size(); ++i) {
            double sum = 0;
            for (std::size_t j = 0; j + 1 < positions.size(); ++j) {
                const double mid = 0.5 * (positions[j] + positions[j + 1]);
                if (mid > chosen[i] && mid < chosen[i + 1]) sum += steps[j];
            }
            if (sum > 0 && actual[i] > 0)
                corrections.push_back({chosen[i], chosen[i + 1], actual[i] / sum});
        }
    }
    report.positions = best;
    report.after = bestCv;

    const double floor1 = mappedTargets ? tween.floor1 : 0.0;
    const double floor2 = mappedTargets ? tween.floor2 : 0.0;
    std::vector<Frame> frames;
    for (int i = 1; i < n; ++i) {
        Frame f;
        f.step = i;
        f.steps = n;
        f.alpha = best[static_cast<std::size_t>(i)];
        f.camera = lerp(path.c1, path.c2, f.alpha);
        f.tf = tfAt(path, f.alpha);
        f.image = imageAt(f.alpha);
        f.target1 = floor1 + (1.0 - f.alpha) * (1.0 - floor1);
        f.target2 = floor2 + f.alpha * (1.0 - floor2);
        f.note = "paced";
        frames.push_back(std::move(f));
    }
    tween.inBetweens = std::move(frames);
    tween.paced = true;
    tween.paceBefore = report.before;
    tween.paceAfter = report.after;
    tween.paceRenders = report.renders;
    return report;
}

}  // namespace tfs::timeline
