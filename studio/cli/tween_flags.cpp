#include "tween_flags.h"

#include <unistd.h>

#include <cstdio>
#include <limits>
#include <sstream>

#include "cli_common.h"
#include "interrupt.h"
#include "tfs/core/error.h"

namespace tfs::cli {

void addTweenFlags(CLI::App& sub, RunChoices& c) {
    sub.add_option("--pace", c.pace,
                   "alpha (default) or even: re-time the in-betweens to equal image change");
    sub.add_flag("--monotone-pacing", c.monotonePacing,
                 "Even pacing keeps S to the keyframes monotone (less even)");
    sub.add_option("--seed", c.seed, "GA seed (default 1)");
    sub.add_option("--generations", c.generations, "GA generations per in-between (default 25)");
    sub.add_option("--population", c.population, "GA population (default 50)");
    sub.add_option("--coherence", c.coherence,
                   "Pull towards the previous frame's TF (default 0: off)");
    sub.add_flag("--no-warm-start", c.noWarmStart, "Do not seed a frame with the previous TF");
    sub.add_flag("--literal-targets", c.literalTargets,
                 "Aim at S = alpha (the paper) instead of the reachable range");
    sub.add_flag("--no-cache", c.noCache, "Neither read nor write OUTDIR/.cache");
    sub.add_flag("-q,--quiet", c.quiet, "No progress on stderr");
}

void watchTween(timeline::TweenOptions& options, bool quiet) {
    options.keepGoing = [] { return !interrupted(); };
    if (quiet) return;
    // On a terminal one line updates in place (at most 5 times a second); in a log, a line per
    // solved in-between.
    const bool tty = isatty(fileno(stderr));
    auto print = [tty](const timeline::TweenProgress& p) {
        char eta[48] = "ETA after the first in-between";
        if (p.eta >= 0) std::snprintf(eta, sizeof eta, "ETA %.0f s", p.eta);
        if (tty) {
            std::fprintf(stderr,
                         "\rtween: segment %d/%d, in-between %d/%d, generation %d/%d, %3.0f %%, "
                         "%.0f s, %s   ",
                         p.segment + 1, p.segments, p.inBetween, p.inBetweens, p.generation,
                         p.maxGenerations, 100 * p.fraction, p.elapsed, eta);
            if (p.solved == p.toSolve) std::fprintf(stderr, "\n");
        } else if (p.solved > 0) {
            std::fprintf(stderr, "tween: %d/%d in-betweens solved, %.0f %%, %.0f s, %s\n", p.solved,
                         p.toSolve, 100 * p.fraction, p.elapsed, eta);
        }
    };
    options.onProgress =
        timeline::throttled(print, tty ? 0.2 : std::numeric_limits<double>::infinity());
}

void addMethodFlag(CLI::App& sub, RunChoices& c) {
    sub.add_option("--method", c.method,
                   "linear, ot (optimal transport) or similarity: overrides every segment");
}

std::vector<std::string> tweenFlagArgs(const RunChoices& c) {
    std::vector<std::string> a;
    std::ostringstream coherence;
    coherence.precision(17);
    coherence << c.coherence;
    if (!c.method.empty()) a.insert(a.end(), {"--method", c.method});
    a.insert(a.end(), {"--pace", c.pace});
    if (c.monotonePacing) a.emplace_back("--monotone-pacing");
    if (c.seed) a.insert(a.end(), {"--seed", std::to_string(*c.seed)});
    if (c.generations) a.insert(a.end(), {"--generations", std::to_string(*c.generations)});
    if (c.population) a.insert(a.end(), {"--population", std::to_string(*c.population)});
    if (c.coherence != 0) a.insert(a.end(), {"--coherence", coherence.str()});
    if (c.noWarmStart) a.emplace_back("--no-warm-start");
    if (c.literalTargets) a.emplace_back("--literal-targets");
    return a;
}

void SegmentChoices::add(CLI::App& sub, RunChoices& c) {
    sub.add_option("--segments", segments,
                   "Solve only segments A-B (0-based) into the tween cache; write nothing else");
    sub.add_option("--cache", c.cacheDir, "Tween cache folder (default OUTDIR/.cache)");
}

void solveSegments(const std::string& project, const RunChoices& choices, const std::string& range,
                   std::optional<timeline::TweenMethod> method) {
    const auto [first, last] = parseRange(range, "--segments");
    if (choices.noCache) throw InputError("--segments", "solves into the cache: drop --no-cache");
    const std::filesystem::path cache = choices.cacheDir.empty()
                                            ? std::filesystem::path(choices.outDir) / ".cache"
                                            : std::filesystem::path(choices.cacheDir);
    LoadedRun run = loadRun(project, choices);
    const int count = static_cast<int>(run.animation.segments.size());
    if (last >= count)
        throw InputError("--segments", range + " is outside the project's segments 0-" +
                                           std::to_string(count - 1));
    // Before the search, not after it.
    prepareCacheFolder(cache, choices.cacheDir.empty() ? "-o" : "--cache");
    watchTween(run.options.tween, choices.quiet);
    if (method) run.options.method = method;
    const auto tweens =
        timeline::tweenSegments(run.volume, run.animation, run.options, first, last);
    for (int s = first; s <= last; ++s) {
        const timeline::SegmentTween& t = tweens[static_cast<std::size_t>(s - first)];
        const timeline::TweenMethod m =
            method.value_or(run.options.method.value_or(run.animation.segments[s].method));
        if (m != timeline::TweenMethod::Similarity)
            std::printf("segment %d: %s, nothing to solve\n", s, timeline::toString(m));
        else
            std::printf("segment %d: similarity, %s in %.1f s (%s)\n", s,
                        t.cacheHit ? "from the cache" : "solved", t.seconds,
                        (cache / ("tween-" + t.cacheKey + ".json")).string().c_str());
    }
}

}  // namespace tfs::cli
