// `tfstudio-cli tween PROJECT.json -o OUTDIR [--method similarity|linear|ot] [--pace alpha|even]
// [--seed N]` renders an animation project (docs/timeline.md): frames, their TFs, display durations
// and metrics. `--segments A-B` only solves those segments into the cache (a farm's tween job).
#include <cstdio>
#include <filesystem>

#include "cli_common.h"
#include "interrupt.h"
#include "tfs/core/error.h"
#include "tfs/export/sequence_folder.h"
#include "tfs/timeline/lod.h"
#include "tween_flags.h"

namespace tfs::cli {
namespace {

struct TweenArgs {
    std::string project;
    RunChoices choices;
    SegmentChoices segments;
};

void run(const TweenArgs& a) {
    if (!a.segments.segments.empty())
        return solveSegments(a.project, a.choices, a.segments.segments, std::nullopt);
    LoadedRun run = loadRun(a.project, a.choices);
    printNotices(run.notices);
    watchTween(run.options.tween, a.choices.quiet);
    const timeline::Animation& animation = run.animation;
    const PreparedVolume& volume = run.volume;
    const timeline::SequenceOptions& options = run.options;
    const auto s = video::exportFolder(volume, animation, options, a.choices.outDir);
    std::printf("%zu frames, non-uniformity %.3f, mean |S - target| %.3f, %s, %.1f s\n",
                s.sequence.frames.size(), s.metrics.nonUniformity, s.metrics.meanTargetError,
                s.metrics.monotone ? "monotone" : "NOT monotone", s.seconds);
}

}  // namespace

void addTweenCommand(CLI::App& app) {
    auto a = std::make_shared<TweenArgs>();
    CLI::App* sub = app.add_subcommand("tween", "Render the frames of an animation project");
    RunChoices& c = a->choices;
    sub->add_option("project", a->project, "Animation project (JSON)")->required();
    sub->add_option("-o,--out", c.outDir, "Output folder")->required();
    addMethodFlag(*sub, c);
    addTweenFlags(*sub, c);
    a->segments.add(*sub, c);
    sub->callback([a] { run(*a); });
}

}  // namespace tfs::cli
