#pragma once
// From a tweened animation to a video: frames made on worker threads ahead of the encoder (a
// bounded queue, consumed in order), rendered at the export size through an on-disk cache,
// optionally captioned, encoded with VideoEncoder. A cancelled or failed export leaves no file
// under the final name.
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/export/frame_cache.h"
#include "tfs/export/overlay.h"
#include "tfs/export/video_encoder.h"
#include "tfs/render/renderer.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::video {

struct Progress {
    int done = 0, total = 0;  ///< frames encoded / to encode
    double elapsedSeconds = 0;
    double etaSeconds = 0;  ///< remaining, from the mean time per frame so far
};
/// Called after each encoded frame; returning false cancels the export.
using ProgressCallback = std::function<bool(const Progress&)>;

struct PipelineOptions {
    int workers = 0;     ///< threads making frames; 0 = hardware threads
    int queueDepth = 0;  ///< frames made ahead of the encoder at most; 0 = 2 x workers
    ProgressCallback progress;
    /// Draws the timeline bar (overlay.h) on every encoded frame. At a constant frame rate a
    /// frame shown for several periods is added once per period, so the bar moves during holds.
    bool progressBar = false;
    /// Sees every frame as it goes to the encoder, in order (tests, previews).
    std::function<void(int frame, const Image& image)> onFrame;
};

/// Removes what a killed export to `out` left behind: ".<name>.tmp-*" beside it (the encoder's
/// temporaries, files or folders) not modified for `minAge` (a live export keeps writing its
/// own). Returns how many went. Throws nothing.
int removeStaleTemporaries(const std::filesystem::path& out, std::chrono::seconds minAge);

/// Makes frame `frame` on worker `worker` (0..workers-1, for per-thread state such as fonts).
using FrameMaker = std::function<Image(int frame, int worker)>;

/// Runs `make` for frames 0..count-1 on the workers and adds frame j to a VideoEncoder at `out`
/// for durations[j] seconds, in order. Returns the encoded frame count (after repetition).
/// Throws InputError naming `out` for zero frames (nothing is written), Error when durations do
/// not match the count, Cancelled when the callback says so, and what `make` or the encoder
/// throws; in every case no file appears under `out`.
int encodeFrames(int count, const FrameMaker& make, const std::vector<double>& durations,
                 const std::filesystem::path& out, const EncoderSettings& settings,
                 const PipelineOptions& options);

/// Renders TF + camera at fixed settings through a FrameCache, counting what it did. Safe to
/// call from several threads.
class FrameRenderer {
  public:
    FrameRenderer(const PreparedVolume& volume, std::string volumeKey, RenderSettings settings,
                  FrameCache cache);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    /// The cached image, else a render (then stored). Throws InputError from the renderer or an
    /// unwritable cache folder.
    Image render(const TransferFunction& tf, const Camera& camera, const Clipping& clipping = {});
    /// The cached image only (counted as a hit), nothing when it is missing or damaged.
    std::optional<Image> load(const TransferFunction& tf, const Camera& camera,
                              const Clipping& clipping = {});
    [[nodiscard]] const RenderSettings& settings() const { return settings_; }
    [[nodiscard]] int rendered() const;
    [[nodiscard]] int cacheHits() const;

  private:
    struct Counters;
    const PreparedVolume& volume_;
    std::string volumeKey_;
    RenderSettings settings_;
    FrameCache cache_;
    std::unique_ptr<Counters> counters_;
};

struct ExportSettings {
    /// Codec, quality, fps; width/height 0 = the animation's size.
    EncoderSettings encoder;
    /// Where rendered frames are kept; empty = no cache.
    std::filesystem::path cacheDir;
    std::string volumeKey;  ///< the volume's identity in the cache (timeline::volumeKey)
    OverlaySettings overlay;
    PipelineOptions pipeline;
    /// Every frame from the cache, none rendered (export --assemble): a frame missing from it
    /// throws InputError naming the first one, before anything is encoded.
    bool cacheOnly = false;
};

struct ExportStats {
    int frames = 0;         ///< distinct frames (the sequence's)
    int rendered = 0;       ///< by the renderer at the export size
    int cacheHits = 0;      ///< read from the frame cache
    int reused = 0;         ///< tween images used as they were (same size and settings)
    int framesWritten = 0;  ///< encoded, after repetition
    double seconds = 0;     ///< wall clock
};

/// Writes the sequence as a video at `out`, frame j shown for durations[j] seconds. Frames whose
/// tween image already has the export size are used as they are; the others are rendered from
/// their TF, camera and clipping. Captions come from the animation's caption track, else the
/// keyframes' labels. Throws as encodeFrames, and InputError for an export size below 1 pixel
/// or, with cacheOnly, a frame not in the cache.
ExportStats exportVideo(const PreparedVolume& volume, const timeline::Animation& animation,
                        const timeline::Sequence& sequence, const std::vector<double>& durations,
                        const std::filesystem::path& out, const ExportSettings& settings);

}  // namespace tfs::video
