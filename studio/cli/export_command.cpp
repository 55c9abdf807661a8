// `tfstudio-cli export PROJECT.json -o OUT.mp4 [--codec ...] [--size WxH] [--captions]`: tweens
// an animation project (with the timeline's tween cache), renders every frame at the export size
// (through the frame cache) and encodes the video (docs/export.md).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "cli_common.h"
#include "interrupt.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/export/pipeline.h"
#include "tfs/export/video_encoder.h"
#include "tfs/timeline/export.h"
#include "tween_flags.h"

namespace tfs::cli {
namespace {

struct ExportArgs {
    std::string project, out, codec, size, preset = "medium", cache;
    std::optional<int> crf;
    std::optional<double> fps;
    int workers = 0;
    bool vfr = false, captions = false, progressBar = false, quiet = false;
    timeline::RunChoices choices;
};

/// The codec: --codec, else the output's extension, else H.264.
video::Codec chooseCodec(const ExportArgs& a) {
    if (!a.codec.empty()) return video::parseCodec(a.codec, "--codec");
    const std::string ext = std::filesystem::path(a.out).extension().string();
    if (ext == ".webm") return video::Codec::VP9;
    if (ext == ".mov") return video::Codec::ProRes;
    if (ext == ".gif") return video::Codec::Gif;
    return video::Codec::H264;
}

video::ProgressCallback progressPrinter(bool quiet) {
    // A Ctrl+C cancels at the next frame: the encoder then removes its temporary file.
    if (quiet) return [](const video::Progress&) { return !interrupted(); };
    // On a terminal the line updates in place; in a log, one line per tenth of the frames.
    const bool tty = isatty(fileno(stderr));
    return [tty](const video::Progress& p) {
        const int tenth = std::max(1, p.total / 10);
        if (tty)
            std::fprintf(stderr, "\rencoding frame %d / %d, %.0f s, ETA %.0f s ", p.done, p.total,
                         p.elapsedSeconds, p.etaSeconds);
        else if (p.done % tenth == 0 || p.done == p.total)
            std::fprintf(stderr, "encoding frame %d / %d, %.0f s, ETA %.0f s\n", p.done, p.total,
                         p.elapsedSeconds, p.etaSeconds);
        if (tty && p.done == p.total) std::fprintf(stderr, "\n");
        return !interrupted();
    };
}

void run(ExportArgs& a) {
    // Every flag is checked before the volume is read or a tween starts.
    video::EncoderSettings enc;
    enc.codec = chooseCodec(a);
    if (!a.size.empty()) std::tie(enc.width, enc.height) = parseSize(a.size);
    if (a.crf) {
        if (*a.crf < 0 || *a.crf > 63) throw InputError("--crf", "must be in 0..63");
        enc.crf = *a.crf;
    }
    if (a.fps && !(*a.fps > 0 && *a.fps <= 240)) throw InputError("--fps", "must be in (0, 240]");
    if (a.workers < 0) throw InputError("--workers", "must be >= 0");
    enc.preset = a.preset;
    enc.vfr = a.vfr;
    const std::filesystem::path out = a.out;
    const std::filesystem::path folder = out.parent_path().empty() ? "." : out.parent_path();
    checkWritable(enc.codec == video::Codec::PngSequence ? folder / ".tfs-probe" : out);
    const std::filesystem::path cache =
        a.cache.empty() ? folder / ".tfs-cache" : std::filesystem::path(a.cache);
    a.choices.outDir = folder.string();
    if (!a.choices.noCache) {
        // Before the tween, not after it: a cache that cannot be a writable folder is bad input.
        std::error_code ec;
        if (std::filesystem::exists(cache, ec) && !std::filesystem::is_directory(cache, ec))
            throw InputError("--cache", cache.string() + " exists and is not a folder");
        std::filesystem::create_directories(cache, ec);
        if (ec)
            throw InputError("--cache", "cannot create the cache folder " + cache.string() + " (" +
                                            ec.message() + ")");
        flagged("--cache", [&] { checkWritable(cache / ".tfs-probe"); });
    }

    timeline::LoadedRun run = timeline::loadRun(a.project, a.choices);
    printNotices(run.notices);
    run.options.tween.keepGoing = [] { return !interrupted(); };
    timeline::Animation& animation = run.animation;
    // The project's fps times the animation (an in-between shows for one period of it); --fps
    // is only the video's frame rate, so a faster rate repeats frames and keeps the timing.
    enc.fps = a.fps.value_or(animation.fps);
    if (!a.choices.noCache) run.options.tween.cacheDir = cache;
    if (!a.quiet) std::fprintf(stderr, "tweening %zu segments\n", animation.segments.size());
    const timeline::Sequence sequence =
        timeline::tweenAnimation(run.volume, animation, run.options);
    const std::vector<double> durations = timeline::frameDurations(animation, sequence);

    video::ExportSettings s;
    s.encoder = enc;
    if (!a.choices.noCache) s.cacheDir = cache / "frames";
    s.volumeKey = run.options.tween.volumeKey;
    s.overlay = {a.captions, a.progressBar};
    s.pipeline.workers = a.workers;
    s.pipeline.progress = progressPrinter(a.quiet);
    // A killed earlier export left its partial video beside OUT: it is of no use (its frames
    // are in the cache), so it goes.
    if (video::removeStaleTemporaries(out, std::chrono::minutes(10)) > 0 && !a.quiet)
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
    timeline::RunChoices& c = a->choices;
    sub->add_option("project", a->project, "Animation project (JSON)")->required();
    sub->add_option("-o,--out", a->out, "Output video (a folder for --codec png)")->required();
    sub->add_option("--codec", a->codec,
                    "h264, h265, vp9, prores, gif or png (default: from the extension, else h264)");
    sub->add_option("--crf", a->crf, "Quality for h264/h265/vp9, lower is better (default 18)");
    sub->add_option("--preset", a->preset, "x264/x265 speed preset (default medium)");
    sub->add_option("--fps", a->fps,
                    "Video frame rate (default: the project's fps; timing stays the project's)");
    sub->add_option("--size", a->size, "Export size N or WxH (default: the project's)");
    sub->add_flag("--vfr", a->vfr, "Variable frame rate: one encoded frame per frame");
    sub->add_flag("--captions", a->captions, "Burn in each keyframe's label");
    sub->add_flag("--progress-bar", a->progressBar, "A thin timeline bar along the bottom");
    sub->add_option("--cache", a->cache, "Frame and tween cache (default OUT's folder/.tfs-cache)");
    sub->add_option("--workers", a->workers, "Render threads (default: all cores)");
    addMethodFlag(*sub, c);
    sub->add_flag("-q,--quiet", a->quiet, "No progress on stderr");
    addTweenFlags(*sub, c);
    sub->callback([a] { run(*a); });
}

}  // namespace tfs::cli
