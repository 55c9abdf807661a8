#include "tfs/timeline/export.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>

#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/io/volume_io.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/fisheye.h"
#include "tfs/timeline/lod.h"
#include "tfs/timeline/pacing.h"
#include "tfs/timeline/project.h"

namespace tfs::timeline {

std::vector<double> frameDurations(const Animation& a, const Sequence& seq) {
    std::vector<double> base, positions;
    double focusPosition = 0;
    std::size_t key = 0;
    for (std::size_t j = 0; j < seq.frames.size(); ++j) {
        double d = 1.0 / a.fps;
        if (seq.frames[j].keyframe) {
            if (key < a.keyframes.size() && !seq.holdsExpanded) d += a.keyframes[key].hold;
            if (a.fisheye && static_cast<std::size_t>(a.fisheye->focus) == key)
                focusPosition = static_cast<double>(j);
            ++key;
        }
        base.push_back(d);
        positions.push_back(static_cast<double>(j));
    }
    if (!a.fisheye) return base;
    const double total = std::accumulate(base.begin(), base.end(), 0.0);
    return fisheyeDurations(base, positions, focusPosition, a.fisheye->distortion, total);
}

namespace {

std::string frameName(std::size_t j, const char* suffix) {
    char name[48];
    std::snprintf(name, sizeof name, "frame_%04zu%s", j, suffix);
    return name;
}

}  // namespace

ExportSummary exportAnimation(const PreparedVolume& volume, const Animation& animation,
                              const SequenceOptions& options, const std::filesystem::path& out) {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    checkWritable(out / "metrics.json");
    ExportSummary s;
    const auto start = std::chrono::steady_clock::now();
    s.sequence = tweenAnimation(volume, animation, options);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    s.metrics = measure(s.sequence, options.tween.metric, options.tween.monotoneTolerance);
    s.durations = frameDurations(animation, s.sequence);
    for (std::size_t j = 0; j < s.sequence.frames.size(); ++j) {
        writePng(out / frameName(j, ".png"), s.sequence.frames[j].image);
        saveTransferFunction(out / frameName(j, ".tf.json"), s.sequence.frames[j].tf);
    }
    nlohmann::json durations{
        {"fps", animation.fps},
        {"total", std::accumulate(s.durations.begin(), s.durations.end(), 0.0)},
        {"durations", s.durations}};
    writeFileAtomic(out / "durations.json", durations.dump(2) + "\n");
    nlohmann::json m = nlohmann::json::parse(metricsJson(s.metrics));
    m["tween_seconds"] = s.seconds;
    // Each segment's entry: how it was made, then how smooth it came out (metricsJson).
    const nlohmann::json measured = m.value("segments", nlohmann::json::array());
    nlohmann::json segments = nlohmann::json::array();
    for (std::size_t i = 0; i < s.sequence.segments.size(); ++i) {
        const SegmentTween& t = s.sequence.segments[i];
        nlohmann::json entry{{"floor_prev", t.floor1},
                             {"floor_next", t.floor2},
                             {"cache_hit", t.cacheHit},
                             {"re_solved", t.resolved},
                             {"held", t.held},
                             {"seconds", t.seconds},
                             {"paced", t.paced},
                             {"pace_cv_before", t.paceBefore},
                             {"pace_cv_after", t.paceAfter},
                             {"pace_renders", t.paceRenders}};
        if (i < measured.size()) entry.update(measured[i]);
        segments.push_back(std::move(entry));
    }
    m["segments"] = segments;
    writeFileAtomic(out / "metrics.json", m.dump(2) + "\n");
    std::vector<double> s1, s2, t1, t2;
    for (const FrameMetrics& f : s.metrics.frames) {
        s1.push_back(f.s1);
        s2.push_back(f.s2);
        t1.push_back(f.target1);
        t2.push_back(f.target2);
    }
    PlotAxes axes;
    axes.title = std::string("Similarity to the keyframes, ") +
                 (options.method ? toString(*options.method) : "per-segment") + " tween" +
                 (options.pace == Pace::Even ? ", even pacing" : "");
    axes.yLabel = "similarity S";
    writePng(out / "similarity.png", plot({{t1, {240, 150, 150}, true, "target, previous"},
                                           {t2, {150, 150, 240}, true, "target, next"},
                                           {s1, {200, 30, 30}, false, "S to previous keyframe"},
                                           {s2, {30, 30, 200}, false, "S to next keyframe"}},
                                          axes));
    return s;
}

SequenceOptions runOptions(const RunChoices& c, const std::string& volumeKey) {
    SequenceOptions o;
    if (!c.method.empty()) o.method = parseMethod(c.method, "--method");
    o.pace = parsePace(c.pace, "--pace");
    o.monotonePacing = c.monotonePacing;
    if (!(c.coherence >= 0)) throw InputError("--coherence", "must be >= 0");
    if (c.seed) o.tween.optimizer.seed = *c.seed;
    if (c.generations) o.tween.optimizer.maxGenerations = *c.generations;
    if (c.population) o.tween.optimizer.population = *c.population;
    o.tween.coherenceWeight = c.coherence;
    o.tween.warmStart = !c.noWarmStart;
    o.tween.mapTargets = !c.literalTargets;
    if (!c.noCache)
        o.tween.cacheDir = c.cacheDir.empty() ? std::filesystem::path(c.outDir) / ".cache"
                                              : std::filesystem::path(c.cacheDir);
    o.tween.volumeKey = volumeKey;
    return o;
}

std::string volumeKey(const Volume& volume) {
    std::string text;
    auto append = [&text](const void* data, std::size_t bytes) {
        text.append(static_cast<const char*>(data), bytes);
    };
    append(volume.dims.data(), sizeof volume.dims);
    append(volume.spacing.data(), sizeof volume.spacing);
    append(volume.origin.data(), sizeof volume.origin);
    append(volume.data.data(), volume.data.size() * sizeof(float));
    return "volume-" + contentHash(text);
}

Image changePlot(const std::vector<const SequenceMetrics*>& runs,
                 const std::vector<std::string>& names) {
    static const std::array<std::array<std::uint8_t, 3>, 4> colours{
        {{230, 120, 0}, {0, 150, 60}, {120, 0, 180}, {0, 0, 0}}};
    std::vector<PlotSeries> series;
    double top = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        PlotSeries p;
        p.rgb = colours[r % colours.size()];
        for (std::size_t j = 1; j < runs[r]->frames.size(); ++j) {
            p.values.push_back(runs[r]->frames[j].labChange);
            top = std::max(top, runs[r]->frames[j].labChange);
        }
        if (r < names.size()) {
            char cv[48];
            std::snprintf(cv, sizeof cv, " (CV %.2f)", runs[r]->nonUniformity);
            p.label = names[r] + cv;
        }
        series.push_back(p);
    }
    PlotAxes axes;
    axes.yMax = top > 0 ? top * 1.05 : 1.0;
    axes.xStart = 1;
    axes.title = "Change between consecutive frames";
    axes.xLabel = "frame (change from the frame before)";
    axes.yLabel = "mean delta E (CIELAB)";
    return plot(series, axes);
}

LoadedRun loadRun(const std::filesystem::path& project, const RunChoices& choices) {
    (void)runOptions(choices, {});  // flags first: a typo must not cost a volume load
    Animation animation = loadProject(project);
    Volume loaded = loadVolume(animation.volume);
    for (std::size_t k = 0; k < animation.tracks.clipping.size(); ++k)
        validate(animation.tracks.clipping[k].clipping, loaded,
                 project.string() + ": tracks.clipping[" + std::to_string(k) + "].clipping");
    std::vector<std::string> notices = loaded.notices;
    if (const std::string n = resolveNamedViews(animation, loaded); !n.empty())
        notices.push_back(n);
    const auto key = volumeKey(loaded);
    LoadedRun run{std::move(animation), PreparedVolume(std::move(loaded)), runOptions(choices, key),
                  std::move(notices)};
    applyLod(run.animation, run.volume, run.options.tween.optimizer, run.options.tween.metric);
    return run;
}

}  // namespace tfs::timeline
