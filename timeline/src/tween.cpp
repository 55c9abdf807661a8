// Segment tweening. The similarity tween solves its in-betweens in order because each frame's
// warm start, coherence reference and monotonicity bound are the frame before it.
#include "tfs/timeline/tween.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/edit/edit.h"
#include "tfs/edit/energy.h"
#include "tfs/render/ray_cache.h"
#include "tfs/similarity/metric.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/interpolate.h"
#include "tfs/timeline/pacing.h"
#include "tfs/timeline/transport.h"

namespace tfs::timeline {

using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

/// `p`, one segment's progress (its counts within the segment), as part of a run begun at
/// `runStart` in which `solvedBefore` in-betweens were done before this segment and `toSolve`
/// are to be solved in all.
TweenProgress restate(TweenProgress p, int segment, int segments, int solvedBefore, int toSolve,
                      Clock::time_point runStart) {
    // The in-between being searched counts by its generations (an upper bound on its share:
    // the stall rule often stops it early).
    const double current = p.inBetween > p.solved && p.maxGenerations > 0
                               ? std::min(1.0, double(p.generation) / p.maxGenerations)
                               : 0.0;
    p.segment = segment;
    p.segments = segments;
    p.solved += solvedBefore;
    p.toSolve = toSolve;
    p.elapsed = std::chrono::duration<double>(Clock::now() - runStart).count();
    p.fraction = toSolve > 0 ? std::min(1.0, (p.solved + current) / toSolve) : 1.0;
    p.eta = p.solved > 0 ? p.elapsed * (1.0 - p.fraction) / p.fraction : -1.0;
    return p;
}

}  // namespace

TweenProgressCallback throttled(TweenProgressCallback report, double seconds) {
    struct Passed {
        int solved = -1;
        double at = -std::numeric_limits<double>::infinity();
    };
    return [report = std::move(report), seconds,
            passed = std::make_shared<Passed>()](const TweenProgress& p) {
        if (p.solved == passed->solved && p.elapsed - passed->at < seconds) return;
        passed->solved = p.solved;
        passed->at = p.elapsed;
        report(p);
    };
}

RenderSettings renderSettings(const Animation& animation) {
    RenderSettings s;
    s.width = animation.width;
    s.height = animation.height;
    return s;
}

namespace {

std::string cameraText(const Camera& c) {
    std::ostringstream o;
    o.precision(17);
    o << c.azimuth << ',' << c.elevation << ',' << c.roll << ',' << c.zoom << ','
      << static_cast<int>(c.projection) << ',' << c.viewAngle;
    if (c.panX != 0.0 || c.panY != 0.0) o << ",pan " << c.panX << ',' << c.panY;
    return o.str();
}

std::string cacheKeyText(const Keyframe& p1, const Keyframe& p2, const Segment& seg,
                         const Camera& camera, const RenderSettings& r, const TweenOptions& o) {
    std::ostringstream k;
    k.precision(17);
    const OptimizerSettings& g = o.optimizer;
    k << "tfstudio-tween-2\n"
      << o.volumeKey << '\n'
      << serializeTransferFunction(p1.tf) << serializeTransferFunction(p2.tf)
      << cameraText(p1.camera.value_or(camera)) << ';' << cameraText(p2.camera.value_or(camera))
      << ';' << cameraText(camera) << '\n'
      << r.width << 'x' << r.height << ',' << r.samplesPerVoxel << ',' << r.opacityUnitDistance
      << ',' << r.valueBins << ',' << r.gradientBins << ',' << r.shading.enabled
      << clippingText(r.clipping) << '\n'
      << seg.frames << ',' << static_cast<int>(seg.easing) << '\n'
      << o.metric << ',' << o.mapTargets << ',' << o.warmStart << ',' << o.coherenceWeight << ','
      << o.monotoneTolerance << '\n'
      << g.population << ',' << g.crossover << ',' << g.mutation << ',' << g.mutationScale << ','
      << g.maxGenerations << ',' << g.elitism << ',' << g.stallGenerations << ',' << g.tolerance
      << ',' << g.relativeTolerance << ',' << g.seed << '\n';
    return k.str();
}

EditSource source(const Keyframe& kf, double alpha, double target) {
    EditSource s;
    s.label = kf.label;
    s.tf = kf.tf;
    s.weight = alpha;
    s.target = target;
    s.camera = kf.camera;
    return s;
}

double termSimilarity(const EditResult& r, std::size_t src) {
    for (const auto& t : r.terms)
        if (t.source == src) return t.similarity;
    throw Error("blend edit reported no term for source " + std::to_string(src));
}

}  // namespace

TransferFunction blendForm(const Keyframe& p1, const Keyframe& p2, bool second) {
    const Keyframe& self = second ? p2 : p1;
    if (!is2D(p1.tf) || !is2D(p2.tf)) return self.tf;
    TransferFunction2D tf;
    tf.name = std::get<TransferFunction2D>(self.tf).name;
    for (const Keyframe* k : {&p1, &p2})
        for (TriangleWidget w : std::get<TransferFunction2D>(k->tf).widgets) {
            if (k != &self) w.maxOpacity = 0.0;
            tf.widgets.push_back(w);
        }
    return tf;
}

SegmentTween tweenSegment(const PreparedVolume& volume, const Keyframe& p1, const Keyframe& p2,
                          const Segment& segment, const Camera& camera,
                          const RenderSettings& render, const TweenOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const int n = segment.frames;
    const Camera c1 = p1.camera.value_or(camera), c2 = p2.camera.value_or(camera);
    SegmentTween out;
    auto frameAt = [&](int i) {
        Frame f;
        f.step = i;
        f.steps = n;
        f.alpha = ease(segment.easing, static_cast<double>(i) / n);
        f.camera = lerp(c1, c2, f.alpha);
        f.target1 = 1.0 - f.alpha;
        f.target2 = f.alpha;
        return f;
    };
    auto finish = [&] {
        out.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return out;
    };

    if (segment.method != TweenMethod::Similarity) {
        const bool ot = segment.method == TweenMethod::OptimalTransport;
        for (int i = 1; i < n; ++i) {
            if (options.keepGoing && !options.keepGoing()) throw Cancelled();
            Frame f = frameAt(i);
            f.tf = ot ? transport(p1.tf, p2.tf, f.alpha) : lerp(p1.tf, p2.tf, f.alpha);
            if (options.images) f.image = tfs::render(volume, f.tf, f.camera, render);
            out.inBetweens.push_back(std::move(f));
        }
        return finish();
    }

    std::filesystem::path cacheFile;
    if (!options.cacheDir.empty()) {
        out.cacheKey = contentHash(cacheKeyText(p1, p2, segment, camera, render, options));
        cacheFile = options.cacheDir / ("tween-" + out.cacheKey + ".json");
        if (std::filesystem::exists(cacheFile)) {
            try {
                const json j = json::parse(readFile(cacheFile));
                out.floor1 = j.at("floor1");
                out.floor2 = j.at("floor2");
                int i = 1;
                for (const json& fj : j.at("frames")) {
                    Frame f = frameAt(i++);
                    f.tf = parseTransferFunction(fj.at("tf").dump(), cacheFile.string());
                    f.target1 = fj.at("target1");
                    f.target2 = fj.at("target2");
                    f.note = fj.at("note");
                    if (options.images) f.image = tfs::render(volume, f.tf, f.camera, render);
                    out.resolved += f.note == "re-solved";
                    out.held += f.note == "held";
                    out.inBetweens.push_back(std::move(f));
                }
                if (static_cast<int>(out.inBetweens.size()) == n - 1) {
                    out.cacheHit = true;
                    return finish();
                }
            } catch (const std::exception&) {
                // A damaged cache entry is recomputed and overwritten, never trusted.
            }
            out = SegmentTween{};
            out.cacheKey = contentHash(cacheKeyText(p1, p2, segment, camera, render, options));
        }
    }
    if (options.cacheOnly)
        throw InputError(cacheFile.empty() ? std::string("tween cache") : cacheFile.string(),
                         "the similarity tween is not solved (missing or damaged)");

    // Floors are the image metric's: what the image terms' targets are mapped onto.
    const auto metric = makeMetric(parseEnergy(options.metric).metric);
    const Image k1 = tfs::render(volume, p1.tf, c1, render);
    const Image k2 = tfs::render(volume, p2.tf, c2, render);
    // floor_k: what keyframe k's similarity is already at with the other keyframe alone.
    out.floor1 = metric->similarity(k1, nullptr, k2);
    out.floor2 = metric->similarity(k2, nullptr, k1);
    TransferFunction prevTf = blendForm(p1, p2, false);
    double prevS1 = 1.0, prevS2 = out.floor2;
    Image prevImage = k1;
    // Progress within this segment; tweenAnimation and tweenSegments restate it for the run.
    TweenProgress progress;
    progress.inBetweens = progress.toSolve = n - 1;
    progress.maxGenerations = options.optimizer.maxGenerations;
    auto report = [&] {
        if (options.onProgress) options.onProgress(restate(progress, 0, 1, 0, n - 1, start));
    };
    const ProgressCallback keepGoing = [&](const Progress& p) {
        progress.generation = p.generation;
        report();
        return !options.keepGoing || options.keepGoing();
    };
    // The in-betweens of a fixed view share one ray cache (their supports are the keyframes').
    RayCacheStore rayCaches;
    for (int i = 1; i < n; ++i) {
        if (options.keepGoing && !options.keepGoing()) throw Cancelled();
        progress.inBetween = i;
        progress.generation = 0;
        Frame f = frameAt(i);
        const double a1 = 1.0 - f.alpha, a2 = f.alpha;
        if (options.mapTargets) {
            f.target1 = out.floor1 + a1 * (1.0 - out.floor1);
            f.target2 = out.floor2 + a2 * (1.0 - out.floor2);
        }
        EditRequest req;
        req.camera = f.camera;
        req.render = render;
        req.metric = options.metric;
        req.optimizerSettings = options.optimizer;
        req.optimizerSettings.seed = options.optimizer.seed + static_cast<std::uint64_t>(i);
        req.operations.push_back(
            {EditOp::Blend, {source(p1, a1, f.target1), source(p2, a2, f.target2)}});
        if (options.warmStart) req.warmStart = {prevTf};
        if (options.coherenceWeight > 0) {
            req.coherenceWeight = options.coherenceWeight;
            req.coherenceTo = prevTf;
        }
        auto violates = [&](const EditResult& r) {
            return termSimilarity(r, 0) > prevS1 + options.monotoneTolerance ||
                   termSimilarity(r, 1) < prevS2 - options.monotoneTolerance;
        };
        EditResult r = runEdit(volume, req, keepGoing, {}, &rayCaches);
        f.note = "solved";
        if (violates(r)) {
            req.coherenceWeight = 4.0 * std::max(options.coherenceWeight, 0.25);
            req.coherenceTo = prevTf;
            req.warmStart = {prevTf};
            EditResult again = runEdit(volume, req, keepGoing, {}, &rayCaches);
            if (!violates(again)) {
                r = std::move(again);
                f.note = "re-solved";
                ++out.resolved;
            } else {
                f.note = "held";
                ++out.held;
            }
        }
        if (f.note == "held") {
            f.tf = prevTf;
            f.image = prevImage;
        } else {
            f.tf = r.tf;
            // Rendered on the direct path, like keyframes, linear frames and cache hits, so the
            // same TF always gives the same pixels (the edit's ray cache may drop samples).
            f.image = tfs::render(volume, f.tf, f.camera, render);
            prevS1 = termSimilarity(r, 0);
            prevS2 = termSimilarity(r, 1);
        }
        prevTf = f.tf;
        prevImage = f.image;
        out.inBetweens.push_back(std::move(f));
        progress.solved = i;
        report();
    }

    if (!cacheFile.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(options.cacheDir, ec);
        if (ec)
            throw InputError(options.cacheDir.string(),
                             "cannot create the tween cache folder (" + ec.message() + ")");
        json frames = json::array();
        for (const Frame& f : out.inBetweens)
            frames.push_back({{"tf", json::parse(serializeTransferFunction(f.tf))},
                              {"target1", f.target1},
                              {"target2", f.target2},
                              {"note", f.note}});
        writeFileAtomic(
            cacheFile,
            json{{"floor1", out.floor1}, {"floor2", out.floor2}, {"frames", frames}}.dump());
    }
    return finish();
}

int sequenceLength(const Animation& animation) {
    int frames = 1;
    for (const Segment& s : animation.segments) frames += s.frames;
    return frames;
}

namespace {

Segment effectiveSegment(const Animation& animation, const SequenceOptions& options,
                         std::size_t s) {
    Segment seg = animation.segments[s];
    if (options.method) seg.method = *options.method;
    return seg;
}

/// A run's progress across its segments: the in-betweens solved before the current segment.
struct RunProgress {
    int segments = 0, toSolve = 0, solvedBefore = 0;
    Clock::time_point start = Clock::now();

    RunProgress(const Animation& animation, const SequenceOptions& options, int first, int last)
        : segments(last - first + 1) {
        for (int s = first; s <= last; ++s) {
            const Segment seg = effectiveSegment(animation, options, static_cast<std::size_t>(s));
            if (seg.method == TweenMethod::Similarity) toSolve += seg.frames - 1;
        }
    }
};

/// Segment s with the run's method override applied, tweened as tweenAnimation does; its
/// progress restated for the run (the `index`th of the run's segments).
SegmentTween tweenOne(const PreparedVolume& volume, const Animation& animation,
                      const SequenceOptions& options, std::size_t s, const TweenOptions& tween,
                      RunProgress& run, int index) {
    const Segment seg = effectiveSegment(animation, options, s);
    TweenOptions t = tween;
    if (tween.onProgress)
        t.onProgress = [&](const TweenProgress& p) {
            tween.onProgress(
                restate(p, index, run.segments, run.solvedBefore, run.toSolve, run.start));
        };
    try {
        SegmentTween out = tweenSegment(volume, animation.keyframes[s], animation.keyframes[s + 1],
                                        seg, animation.camera, renderSettings(animation), t);
        if (seg.method == TweenMethod::Similarity) run.solvedBefore += seg.frames - 1;
        return out;
    } catch (const InputError& e) {
        if (!tween.cacheOnly) throw;
        // Which segment is missing matters more to the reader than the cache file's name.
        throw InputError("segment " + std::to_string(s) + " (keyframes " + std::to_string(s) +
                         " -> " + std::to_string(s + 1) + ")" + ": " + e.what());
    }
}

}  // namespace

std::vector<SegmentTween> tweenSegments(const PreparedVolume& volume, const Animation& animation,
                                        const SequenceOptions& options, int first, int last) {
    validate(animation, "animation");
    const int count = static_cast<int>(animation.segments.size());
    if (first < 0 || last < first || last >= count)
        throw InputError("segments", std::to_string(first) + "-" + std::to_string(last) +
                                         " is outside the animation's segments 0-" +
                                         std::to_string(count - 1));
    TweenOptions tween = options.tween;
    tween.images = false;
    RunProgress run(animation, options, first, last);
    std::vector<SegmentTween> out;
    for (int s = first; s <= last; ++s)
        out.push_back(tweenOne(volume, animation, options, static_cast<std::size_t>(s), tween, run,
                               s - first));
    return out;
}

Sequence tweenAnimation(const PreparedVolume& volume, const Animation& animation,
                        const SequenceOptions& options) {
    validate(animation, "animation");
    const RenderSettings render = renderSettings(animation);
    // Pacing measures the in-betweens' images.
    TweenOptions tween = options.tween;
    if (options.pace == Pace::Even) tween.images = true;
    Sequence seq;
    auto keyframe = [&](std::size_t k, int segment, int step, int steps) {
        Frame f;
        const Keyframe& kf = animation.keyframes[k];
        f.tf = kf.tf;
        f.camera = kf.camera.value_or(animation.camera);
        if (tween.images) f.image = tfs::render(volume, f.tf, f.camera, render);
        f.segment = segment;
        f.step = step;
        f.steps = steps;
        f.keyframe = true;
        f.alpha = step == 0 ? 0.0 : 1.0;
        f.target1 = 1.0 - f.alpha;
        f.target2 = f.alpha;
        return f;
    };
    seq.frames.push_back(keyframe(0, 0, 0, animation.segments.at(0).frames));
    RunProgress run(animation, options, 0, static_cast<int>(animation.segments.size()) - 1);
    for (std::size_t s = 0; s < animation.segments.size(); ++s) {
        const Segment seg = effectiveSegment(animation, options, s);
        SegmentTween t = tweenOne(volume, animation, options, s, tween, run, static_cast<int>(s));
        if (options.pace == Pace::Even) {
            PacingOptions pacing;
            if (options.monotonePacing) pacing.metric = options.tween.metric;
            pacing.monotoneTolerance = options.tween.monotoneTolerance;
            paceSegment(volume, animation.keyframes[s], animation.keyframes[s + 1], seg,
                        animation.camera, render,
                        seg.method == TweenMethod::Similarity && options.tween.mapTargets, t,
                        pacing);
        }
        // Keyframes aim at the other keyframe's floor (a later keyframe belongs to the segment
        // before it, so only the very first opening keyframe takes this segment's floor).
        if (s == 0 && seg.method == TweenMethod::Similarity && options.tween.mapTargets)
            seq.frames.back().target2 = t.floor2;
        for (Frame& f : t.inBetweens) {
            f.segment = static_cast<int>(s);
            seq.frames.push_back(f);
        }
        t.inBetweens.clear();  // the frames live in seq.frames
        seq.segments.push_back(std::move(t));
        seq.frames.push_back(keyframe(s + 1, static_cast<int>(s), seg.frames, seg.frames));
        if (seg.method == TweenMethod::Similarity && options.tween.mapTargets)
            seq.frames.back().target1 = seq.segments.back().floor1;
    }
    applyTracks(volume, animation, seq);
    return seq;
}

}  // namespace tfs::timeline
