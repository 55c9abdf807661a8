// `tfstudio-cli export PROJECT.json -o OUT.mp4 [--codec ...] [--size WxH] [--captions]
// [--orientation-marker] [--scale-bar] [--burn-in FIELDS]`: tweens
// an animation project (with the timeline's tween cache), renders every frame at the export size
// (through the frame cache) and encodes the video (docs/export.md). In pieces, for a farm
// (docs/farm.md): `--frames A-B` renders only those frames into the cache, `--assemble` encodes
// from the cache alone.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cli_common.h"
#include "export_flags.h"
#include "interrupt.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/export/frame_range.h"
#include "tfs/export/pipeline.h"
#include "tfs/timeline/durations.h"
#include "tween_flags.h"

namespace tfs::cli {
namespace {

struct ExportArgs {
    std::string project, out, cache, frames;
    ExportFlags video;
    int workers = 0;
    bool assemble = false;
    RunChoices choices;
};

video::ProgressCallback progressPrinter(bool quiet, const char* what) {
    // A Ctrl+C cancels at the next frame: the encoder then removes its temporary file.
    if (quiet) return [](const video::Progress&) { return !interrupted(); };
    // On a terminal the line updates in place; in a log, one line per tenth of the frames.
    const bool tty = isatty(fileno(stderr));
    return [tty, what](const video::Progress& p) {
        const int tenth = std::max(1, p.total / 10);
        if (tty)
            std::fprintf(stderr, "\r%s frame %d / %d, %.0f s, ETA %.0f s ", what, p.done, p.total,
                         p.elapsedSeconds, p.etaSeconds);
        else if (p.done % tenth == 0 || p.done == p.total)
            std::fprintf(stderr, "%s frame %d / %d, %.0f s, ETA %.0f s\n", what, p.done, p.total,
                         p.elapsedSeconds, p.etaSeconds);
        if (tty && p.done == p.total) std::fprintf(stderr, "\n");
        return !interrupted();
    };
}

void run(ExportArgs& a) {
    // Every flag is checked before the volume is read or a tween starts.
    video::EncoderSettings enc = a.video.encoder(a.out);
    if (a.workers < 0) throw InputError("--workers", "must be >= 0");
    std::optional<std::pair<int, int>> range;
    if (!a.frames.empty()) range = parseRange(a.frames, "--frames");
    const bool chunked = range || a.assemble;
    if (chunked && a.choices.noCache)
        throw InputError(range ? "--frames" : "--assemble",
                         "works through the cache: drop --no-cache");
    const std::filesystem::path out = a.out;
    const std::filesystem::path folder = out.parent_path().empty() ? "." : out.parent_path();
    // A range of frames writes no video, so OUT's folder need not take one.
    if (!range) checkWritable(enc.codec == video::Codec::PngSequence ? folder / ".tfs-probe" : out);
    const std::filesystem::path cache =
        a.cache.empty() ? folder / ".tfs-cache" : std::filesystem::path(a.cache);
    a.choices.outDir = folder.string();
    // Before the tween, not after it: a cache that cannot be a writable folder is bad input.
    if (!a.choices.noCache) prepareCacheFolder(cache, "--cache");

    LoadedRun run = loadRun(a.project, a.choices);
    printNotices(run.notices);
    watchTween(run.options.tween, a.choices.quiet);
    // A piece needs the frames' TFs only (it renders its frames itself, at the export size);
    // an assembly solves nothing either.
    run.options.tween.images = !chunked;
    run.options.tween.cacheOnly = a.assemble;
    timeline::Animation& animation = run.animation;
    // Patient fields are read (from the DICOM) only when --burn-in asks, and only for a video.
    const Annotations annotations =
        range ? Annotations{} : a.video.annotations.annotations(animation.volume, "");
    if (range && range->second >= timeline::sequenceLength(animation))
        throw InputError("--frames", a.frames + " is outside the project's frames 0-" +
                                         std::to_string(timeline::sequenceLength(animation) - 1));
    // The project's fps times the animation (an in-between shows for one period of it); --fps
    // is only the video's frame rate, so a faster rate repeats frames and keeps the timing.
    if (enc.fps == 0) enc.fps = animation.fps;
    if (!a.choices.noCache) run.options.tween.cacheDir = cache;
    if (!a.choices.quiet)
        std::fprintf(stderr, "tweening %zu segments\n", animation.segments.size());
    const timeline::Sequence sequence =
        timeline::tweenAnimation(run.volume, animation, run.options);

    video::ExportSettings s;
    s.encoder = enc;
    if (!a.choices.noCache) s.cacheDir = cache / "frames";
    s.volumeKey = run.options.tween.volumeKey;
    s.overlay = {a.video.captions, a.video.progressBar, annotations};
    if (annotations.any()) {
        std::vector<Camera> cameras;
        for (const timeline::Frame& f : sequence.frames) cameras.push_back(f.camera);
        AnnotationFlags::printNotices(run.volume.volume(), cameras, annotations);
    }
    s.pipeline.workers = a.workers;
    s.cacheOnly = a.assemble;
    if (range) {
        s.pipeline.progress = progressPrinter(a.choices.quiet, "rendering");
        const video::FrameRangeStats st = video::renderFrameRange(run.volume, animation, sequence,
                                                                  range->first, range->second, s);
        std::printf("%s: frames %d-%d of 0-%zu (%d rendered, %d from the frame cache), %.1f s\n",
                    s.cacheDir.string().c_str(), range->first, range->second,
                    sequence.frames.size() - 1, st.rendered, st.cacheHits, st.seconds);
        return;
    }
    const std::vector<double> durations = timeline::frameDurations(animation, sequence);
    s.pipeline.progress = progressPrinter(a.choices.quiet, "encoding");
    // A killed earlier export left its partial video beside OUT: it is of no use (its frames
    // are in the cache), so it goes.
    if (video::removeStaleTemporaries(out, std::chrono::minutes(10)) > 0 && !a.choices.quiet)
        std::fprintf(stderr, "removed the partial video of an earlier, interrupted export\n");
    const video::ExportStats st =
        video::exportVideo(run.volume, animation, sequence, durations, out, s);
    double total = 0;
    for (double d : durations) total += d;
    std::printf(
        "%s: %d frames (%d rendered, %d from the frame cache, %d tween images), %d encoded, "
        "%.2f s of video, %s, export %.1f s\n",
        out.string().c_str(), st.frames, st.rendered, st.cacheHits, st.reused, st.framesWritten,
        total, video::toString(enc.codec), st.seconds);
}

}  // namespace

void addExportCommand(CLI::App& app) {
    auto a = std::make_shared<ExportArgs>();
    CLI::App* sub = app.add_subcommand("export", "Tween an animation project and encode a video");
    RunChoices& c = a->choices;
    sub->add_option("project", a->project, "Animation project (JSON)")->required();
    sub->add_option("-o,--out", a->out, "Output video (a folder for --codec png)")->required();
    a->video.add(*sub);
    sub->add_option("--cache", a->cache, "Frame and tween cache (default OUT's folder/.tfs-cache)");
    sub->add_option("--workers", a->workers, "Render threads (default: all cores)");
    auto* frames = sub->add_option(
        "--frames", a->frames, "Render only frames A-B (0-based) into the frame cache; no video");
    sub->add_flag("--assemble", a->assemble,
                  "Encode from the caches alone, rendering and solving nothing")
        ->excludes(frames);
    addMethodFlag(*sub, c);
    addTweenFlags(*sub, c);
    sub->callback([a] { run(*a); });
}

}  // namespace tfs::cli
