#include "tfs/export/sequence_folder.h"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>

#include "tfs/core/atomic_file.h"
#include "tfs/export/run_plots.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/durations.h"

namespace tfs::video {
namespace {

using namespace timeline;

std::string frameName(std::size_t j, const char* suffix) {
    char name[48];
    std::snprintf(name, sizeof name, "frame_%04zu%s", j, suffix);
    return name;
}

/// metrics.json: the run's smoothness measures, each segment's entry saying how it was made
/// (cache, re-solve, pacing) before how smooth it came out.
std::string metricsFile(const FolderExport& s) {
    nlohmann::json m = nlohmann::json::parse(metricsJson(s.metrics));
    m["tween_seconds"] = s.seconds;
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
    return m.dump(2) + "\n";
}

}  // namespace

FolderExport exportFolder(const PreparedVolume& volume, const Animation& animation,
                          const SequenceOptions& options, const std::filesystem::path& out) {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    checkWritable(out / "metrics.json");
    FolderExport s;
    const auto start = std::chrono::steady_clock::now();
    s.sequence = tweenAnimation(volume, animation, options);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    s.metrics = measure(s.sequence, options.tween.metric, options.tween.monotoneTolerance);
    s.durations = frameDurations(animation, s.sequence);
    for (std::size_t j = 0; j < s.sequence.frames.size(); ++j) {
        writePng(out / frameName(j, ".png"), s.sequence.frames[j].image);
        saveTransferFunction(out / frameName(j, ".tf.json"), s.sequence.frames[j].tf);
    }
    const nlohmann::json durations{
        {"fps", animation.fps},
        {"total", std::accumulate(s.durations.begin(), s.durations.end(), 0.0)},
        {"durations", s.durations}};
    writeFileAtomic(out / "durations.json", durations.dump(2) + "\n");
    writeFileAtomic(out / "metrics.json", metricsFile(s));
    const std::string title = std::string("Similarity to the keyframes, ") +
                              (options.method ? toString(*options.method) : "per-segment") +
                              " tween" + (options.pace == Pace::Even ? ", even pacing" : "");
    writePng(out / "similarity.png", similarityPlot(s.metrics, title));
    return s;
}

}  // namespace tfs::video
