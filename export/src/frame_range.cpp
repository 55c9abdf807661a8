#include "tfs/export/frame_range.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>

#include "tfs/core/error.h"
#include "tfs/core/parallel.h"

namespace tfs::video {

RenderSettings exportRenderSettings(const timeline::Animation& animation,
                                    const EncoderSettings& encoder, int workers,
                                    const std::filesystem::path& out) {
    int width = encoder.width, height = encoder.height;
    if (width == 0 && height == 0) {
        width = animation.width;
        height = animation.height;
    }
    if (width < 1 || height < 1)
        throw InputError(out.string(), "export size " + std::to_string(width) + "x" +
                                           std::to_string(height) + " is below 1 pixel");
    RenderSettings render = timeline::renderSettings(animation);
    render.width = width;
    render.height = height;
    // Frames in parallel, each on its share of the cores (all of them when there are few frames).
    render.threads = std::max(1, resolveThreads(0) / std::max(1, workers));
    return render;
}

FrameRangeStats renderFrameRange(const PreparedVolume& volume, const timeline::Animation& animation,
                                 const timeline::Sequence& sequence, int first, int last,
                                 const ExportSettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    const int count = static_cast<int>(sequence.frames.size());
    if (settings.cacheDir.empty())
        throw InputError("frame range", "rendering a range of frames needs a frame cache");
    if (first < 0 || last < first || last >= count)
        throw InputError("frames", std::to_string(first) + "-" + std::to_string(last) +
                                       " is outside the sequence's frames 0-" +
                                       std::to_string(count - 1));
    const int frames = last - first + 1;
    const int workers = std::min(resolveThreads(settings.pipeline.workers), frames);
    const RenderSettings render =
        exportRenderSettings(animation, settings.encoder, workers, settings.cacheDir);
    FrameRenderer renderer(volume, settings.volumeKey, render, FrameCache(settings.cacheDir));
    std::atomic<int> done{0};
    std::atomic<bool> cancelled{false};
    std::mutex progressMutex;
    parallelFor(frames, workers, [&](int i) {
        if (cancelled) return;
        const timeline::Frame& f = sequence.frames[static_cast<std::size_t>(first + i)];
        (void)renderer.render(f.tf, f.camera, f.clipping);
        if (!settings.pipeline.progress) return;
        std::lock_guard lock(progressMutex);
        Progress p;
        p.done = ++done;
        p.total = frames;
        p.elapsedSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        p.etaSeconds = p.elapsedSeconds / p.done * (frames - p.done);
        if (!settings.pipeline.progress(p)) cancelled = true;
    });
    if (cancelled) throw Cancelled();
    FrameRangeStats stats;
    stats.rendered = renderer.rendered();
    stats.cacheHits = renderer.cacheHits();
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

int firstMissingFrame(const timeline::Animation& animation, const timeline::Sequence& sequence,
                      const ExportSettings& settings) {
    const RenderSettings render =
        exportRenderSettings(animation, settings.encoder, 1, settings.cacheDir);
    const FrameCache cache(settings.cacheDir);
    for (std::size_t j = 0; j < sequence.frames.size(); ++j) {
        const timeline::Frame& f = sequence.frames[j];
        RenderSettings clipped = render;
        clipped.clipping = f.clipping;
        if (!cache.contains(frameKey(settings.volumeKey, f.tf, f.camera, clipped)))
            return static_cast<int>(j);
    }
    return -1;
}

}  // namespace tfs::video
