// `tfstudio-cli compare PROJECT.json -o OUTDIR`: the same keyframes tweened linearly, by optimal
// transport and by similarity, each into its own folder, with the metric sets, one plot of the
// frame changes and a video of the three side by side. `--segments A-B` only solves the
// similarity tween of those segments into the cache.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "interrupt.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/export/comparison.h"
#include "tfs/export/run_plots.h"
#include "tfs/export/sequence_folder.h"
#include "tfs/timeline/lod.h"
#include "tween_flags.h"

namespace tfs::cli {
namespace {

struct CompareArgs {
    std::string project;
    RunChoices choices;
    SegmentChoices segments;
};

void run(const CompareArgs& a) {
    // Only the similarity tween has something to solve and cache.
    if (!a.segments.segments.empty())
        return solveSegments(a.project, a.choices, a.segments.segments,
                             timeline::TweenMethod::Similarity);
    LoadedRun run = loadRun(a.project, a.choices);
    printNotices(run.notices);
    watchTween(run.options.tween, a.choices.quiet);
    const timeline::Animation& animation = run.animation;
    const PreparedVolume& volume = run.volume;
    timeline::SequenceOptions& options = run.options;
    const std::filesystem::path out = a.choices.outDir;
    nlohmann::json summary;
    std::vector<video::FolderExport> runs;
    using timeline::TweenMethod;
    const std::vector<TweenMethod> methods{TweenMethod::Linear, TweenMethod::OptimalTransport,
                                           TweenMethod::Similarity};
    for (TweenMethod method : methods) {
        options.method = method;
        const std::string name = timeline::toString(method);
        runs.push_back(video::exportFolder(volume, animation, options, out / name));
        const auto& m = runs.back().metrics;
        double largestStep = 0;
        for (const auto& seg : m.segments) largestStep = std::max(largestStep, seg.maxStepShare);
        summary[name] = {{"non_uniformity", m.nonUniformity},
                         {"mean_target_error", m.meanTargetError},
                         {"monotone", m.monotone},
                         {"max_step_share", largestStep},
                         {"max_grain_ratio", m.maxGrainRatio},
                         {"seconds", runs.back().seconds}};
        std::printf(
            "%-10s non-uniformity %.3f, largest step %.0f %% of its segment, grain %.2f x the "
            "keyframes', mean |S - target| %.3f, %s, %.1f s\n",
            name.c_str(), m.nonUniformity, 100 * largestStep, m.maxGrainRatio, m.meanTargetError,
            m.monotone ? "monotone" : "NOT monotone", runs.back().seconds);
    }
    writeFileAtomic(out / "compare.json", summary.dump(2) + "\n");
    // Mean delta E between consecutive frames. Listed linear, similarity, ot so that the plot keeps
    // its colours (orange, green) and optimal transport comes in purple.
    const Image change = video::changePlot({&runs[0].metrics, &runs[2].metrics, &runs[1].metrics},
                                           {"linear", "similarity", "ot"});
    writePng(out / "change.png", change);
    // The comparison video (docs/export.md): the three tweens left to right in the order above,
    // captions on, the change plot below.
    video::ComparisonSettings video;
    video.encoder.fps = animation.fps;
    std::vector<video::ComparisonColumn> columns;
    for (std::size_t r = 0; r < runs.size(); ++r)
        columns.push_back({video::columnTitle(methods[r]), &runs[r].sequence});
    const int encoded = video::writeComparison(animation, columns, change, runs.back().durations,
                                               out / "comparison.mp4", video);
    std::printf("comparison video: %s (%d frames)\n", (out / "comparison.mp4").string().c_str(),
                encoded);
}

}  // namespace

void addCompareCommand(CLI::App& app) {
    auto a = std::make_shared<CompareArgs>();
    CLI::App* sub = app.add_subcommand(
        "compare", "Tween a project linearly, by optimal transport and by similarity; compare");
    RunChoices& c = a->choices;
    sub->add_option("project", a->project, "Animation project (JSON)")->required();
    sub->add_option("-o,--out", c.outDir, "Output folder (linear/, ot/, similarity/, compare.json)")
        ->required();
    addTweenFlags(*sub, c);
    a->segments.add(*sub, c);
    sub->callback([a] { run(*a); });
}

}  // namespace tfs::cli
