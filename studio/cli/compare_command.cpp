// `tfstudio-cli compare PROJECT.json -o OUTDIR`: the same keyframes tweened linearly and by
// similarity, each into its own folder, with both metric sets and a plot of the frame changes.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/export/comparison.h"
#include "tfs/timeline/export.h"
#include "tfs/timeline/lod.h"
#include "tween_flags.h"

namespace tfs::cli {
namespace {

struct CompareArgs {
    std::string project;
    timeline::RunChoices choices;
};

void run(const CompareArgs& a) {
    timeline::LoadedRun run = timeline::loadRun(a.project, a.choices);
    const timeline::Animation& animation = run.animation;
    const PreparedVolume& volume = run.volume;
    timeline::SequenceOptions& options = run.options;
    const std::filesystem::path out = a.choices.outDir;
    nlohmann::json summary;
    std::vector<timeline::ExportSummary> runs;
    for (auto method : {timeline::TweenMethod::Linear, timeline::TweenMethod::Similarity}) {
        options.method = method;
        const std::string name = timeline::toString(method);
        runs.push_back(timeline::exportAnimation(volume, animation, options, out / name));
        const auto& m = runs.back().metrics;
        summary[name] = {{"non_uniformity", m.nonUniformity},
                         {"mean_target_error", m.meanTargetError},
                         {"monotone", m.monotone},
                         {"seconds", runs.back().seconds}};
        std::printf("%-10s non-uniformity %.3f, mean |S - target| %.3f, %s, %.1f s\n", name.c_str(),
                    m.nonUniformity, m.meanTargetError, m.monotone ? "monotone" : "NOT monotone",
                    runs.back().seconds);
    }
    writeFileAtomic(out / "compare.json", summary.dump(2) + "\n");
    // Orange: linear, green: similarity (mean delta E between consecutive frames).
    const Image change =
        timeline::changePlot({&runs[0].metrics, &runs[1].metrics}, {"linear", "similarity"});
    writePng(out / "change.png", change);
    // The comparison video (docs/export.md): linear left, similarity right, captions on, the
    // change plot below.
    video::ComparisonSettings video;
    video.encoder.fps = animation.fps;
    const int encoded =
        video::writeComparison(animation, runs[0].sequence, runs[1].sequence, change,
                               runs[1].durations, out / "comparison.mp4", video);
    std::printf("comparison video: %s (%d frames)\n", (out / "comparison.mp4").string().c_str(),
                encoded);
}

}  // namespace

void addCompareCommand(CLI::App& app) {
    auto a = std::make_shared<CompareArgs>();
    CLI::App* sub =
        app.add_subcommand("compare", "Tween a project linearly and by similarity; compare");
    timeline::RunChoices& c = a->choices;
    sub->add_option("project", a->project, "Animation project (JSON)")->required();
    sub->add_option("-o,--out", c.outDir, "Output folder (linear/, similarity/, compare.json)")
        ->required();
    addTweenFlags(*sub, c);
    sub->callback([a] { run(*a); });
}

}  // namespace tfs::cli
