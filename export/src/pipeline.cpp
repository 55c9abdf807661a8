// The export pipeline. Workers claim frame numbers in order but never more than queueDepth ahead
// of the encoder, so memory stays bounded at any length; the encoder thread (the caller) takes
// the frames strictly in order.
#include "tfs/export/pipeline.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "tfs/core/error.h"
#include "tfs/core/parallel.h"
#include "tfs/export/frame_range.h"

namespace tfs::video {

int removeStaleTemporaries(const std::filesystem::path& out, std::chrono::seconds minAge) {
    namespace fs = std::filesystem;
    const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    std::string prefix = ".";  // built in steps: GCC 12 warns (-Wrestrict) on "." + s + "..."
    prefix += out.filename().string();
    prefix += ".tmp-";
    std::error_code ec;
    int removed = 0;
    const auto now = fs::file_time_type::clock::now();
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        // ".NAME.tmp-<pid>-<random>": a leftover of a process that is gone goes at once (a
        // kill -9 leaves one); one whose process still runs stays; an older name, by its age.
        const std::string rest = name.substr(prefix.size());
        const std::size_t dash = rest.find('-');
        bool dead = false, alive = false;
        if (dash != std::string::npos && dash > 0 && rest.find_first_not_of("0123456789") == dash) {
            const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
            if (pid == getpid()) continue;  // this export's own
            dead = pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
            alive = !dead;
        }
        std::error_code timeError;
        const auto written = fs::last_write_time(it->path(), timeError);
        if (alive || (!dead && (timeError || now - written < minAge))) continue;
        std::error_code ignored;
        if (fs::remove_all(it->path(), ignored) > 0) ++removed;
    }
    return removed;
}

namespace {

/// The queue between the workers and the encoder; its destructor stops and joins the workers,
/// so an exception on the encoder side never leaves a thread running.
class FrameQueue {
  public:
    FrameQueue(int count, int workers, int depth, const FrameMaker& make)
        : count_(count), depth_(depth), make_(make) {
        for (int w = 0; w < workers; ++w) threads_.emplace_back([this, w] { work(w); });
    }
    ~FrameQueue() {
        {
            std::lock_guard lock(mutex_);
            stop_ = true;
        }
        wantWork_.notify_all();
        for (std::thread& t : threads_) t.join();
    }
    FrameQueue(const FrameQueue&) = delete;
    FrameQueue& operator=(const FrameQueue&) = delete;

    /// Frame j (j = 0, 1, ... in order); rethrows a worker's exception.
    Image take(int j) {
        std::unique_lock lock(mutex_);
        haveFrame_.wait(lock, [&] { return ready_.count(j) > 0 || error_; });
        if (error_) std::rethrow_exception(error_);
        Image image = std::move(ready_[j]);
        ready_.erase(j);
        consumed_ = j + 1;
        lock.unlock();
        wantWork_.notify_all();
        return image;
    }

  private:
    void work(int w) {
        for (;;) {
            std::unique_lock lock(mutex_);
            wantWork_.wait(lock,
                           [&] { return stop_ || next_ >= count_ || next_ < consumed_ + depth_; });
            if (stop_ || next_ >= count_) return;
            const int j = next_++;
            lock.unlock();
            try {
                Image image = make_(j, w);
                lock.lock();
                ready_.emplace(j, std::move(image));
            } catch (...) {
                lock.lock();
                if (!error_) error_ = std::current_exception();
                stop_ = true;
            }
            lock.unlock();
            haveFrame_.notify_all();
        }
    }

    const int count_, depth_;
    const FrameMaker& make_;
    std::mutex mutex_;
    std::condition_variable wantWork_, haveFrame_;
    int next_ = 0, consumed_ = 0;
    bool stop_ = false;
    std::exception_ptr error_;
    std::map<int, Image> ready_;
    std::vector<std::thread> threads_;
};

}  // namespace

int encodeFrames(int count, const FrameMaker& make, const std::vector<double>& durations,
                 const std::filesystem::path& out, const EncoderSettings& settings,
                 const PipelineOptions& options) {
    if (count <= 0) throw InputError(out.string(), "no frames to encode");
    if (durations.size() != static_cast<std::size_t>(count))
        throw Error("encodeFrames: " + std::to_string(durations.size()) + " durations for " +
                    std::to_string(count) + " frames");
    const auto start = std::chrono::steady_clock::now();
    VideoEncoder encoder(out, settings);  // checks the folder before any frame is made
    const int workers = std::min(resolveThreads(options.workers), count);
    const int depth = options.queueDepth > 0 ? options.queueDepth : 2 * workers;
    // With a moving bar at a constant rate each period is its own frame: repeats decided here
    // by the encoder's own rounding (frameRepeats), each added for exactly one period.
    const bool perPeriod = options.progressBar && !settings.vfr;
    const std::vector<int> repeats =
        perPeriod ? frameRepeats(durations, settings.fps) : std::vector<int>();
    const std::vector<double> fractions = progressFractions(durations);
    int periods = 0, shown = 0;
    for (int r : repeats) periods += r;
    FrameQueue queue(count, workers, depth, make);  // destroyed (joined) before the encoder
    for (int j = 0; j < count; ++j) {
        Image image = queue.take(j);
        if (options.onFrame) options.onFrame(j, image);
        const auto k = static_cast<std::size_t>(j);
        if (perPeriod) {
            for (int r = 0; r < repeats[k]; ++r, ++shown) {
                Image period = image;
                drawProgressBar(period, (shown + 0.5) / periods);
                encoder.add(period, 1.0 / settings.fps);
            }
        } else {
            if (options.progressBar) drawProgressBar(image, fractions[k]);
            encoder.add(image, durations[k]);
        }
        if (options.progress) {
            Progress p;
            p.done = j + 1;
            p.total = count;
            p.elapsedSeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            p.etaSeconds = p.elapsedSeconds / p.done * (count - p.done);
            if (!options.progress(p)) throw Cancelled();
        }
    }
    encoder.finish();
    return encoder.framesWritten();
}

struct FrameRenderer::Counters {
    std::atomic<int> rendered{0}, hits{0};
};

FrameRenderer::FrameRenderer(const PreparedVolume& volume, std::string volumeKey,
                             RenderSettings settings, FrameCache cache)
    : volume_(volume),
      volumeKey_(std::move(volumeKey)),
      settings_(settings),
      cache_(std::move(cache)),
      counters_(std::make_unique<Counters>()) {}

FrameRenderer::~FrameRenderer() = default;

Image FrameRenderer::render(const TransferFunction& tf, const Camera& camera,
                            const Clipping& clipping) {
    RenderSettings settings = settings_;
    settings.clipping = clipping;
    std::string key;
    if (cache_.enabled()) {
        key = frameKey(volumeKey_, tf, camera, settings);
        if (auto hit = cache_.load(key, settings_.width, settings_.height)) {
            ++counters_->hits;
            return std::move(*hit);
        }
    }
    Image image = tfs::render(volume_, tf, camera, settings);
    ++counters_->rendered;
    if (cache_.enabled()) cache_.store(key, image);
    return image;
}

std::optional<Image> FrameRenderer::load(const TransferFunction& tf, const Camera& camera,
                                         const Clipping& clipping) {
    RenderSettings settings = settings_;
    settings.clipping = clipping;
    auto hit =
        cache_.load(frameKey(volumeKey_, tf, camera, settings), settings_.width, settings_.height);
    if (hit) ++counters_->hits;
    return hit;
}

int FrameRenderer::rendered() const { return counters_->rendered; }
int FrameRenderer::cacheHits() const { return counters_->hits; }

namespace {

/// The settings the timeline rendered its frames with, at another size: the same pixels.
bool sameRender(const RenderSettings& a, const RenderSettings& b) {
    return frameKey("", {}, {}, a) == frameKey("", {}, {}, b);
}

}  // namespace

ExportStats exportVideo(const PreparedVolume& volume, const timeline::Animation& animation,
                        const timeline::Sequence& sequence, const std::vector<double>& durations,
                        const std::filesystem::path& out, const ExportSettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    EncoderSettings encoder = settings.encoder;
    const int count = static_cast<int>(sequence.frames.size());
    const int workers = std::min(resolveThreads(settings.pipeline.workers), std::max(count, 1));
    const RenderSettings render = exportRenderSettings(animation, encoder, workers, out);
    encoder.width = render.width;
    encoder.height = render.height;
    const bool reusable =
        !settings.cacheOnly && sameRender(render, timeline::renderSettings(animation));
    const std::filesystem::path& cacheDir = settings.cacheDir;
    if (settings.cacheOnly) {
        if (cacheDir.empty()) throw InputError(out.string(), "assembling needs a frame cache");
        const int missing = firstMissingFrame(animation, sequence, settings);
        if (missing >= 0)
            throw InputError(cacheDir.string(), "frame " + std::to_string(missing) + " of 0-" +
                                                    std::to_string(count - 1) +
                                                    " is not in the frame cache");
    }
    FrameRenderer renderer(volume, settings.volumeKey, render, FrameCache(settings.cacheDir));

    std::vector<std::string> labels;
    for (const timeline::Keyframe& k : animation.keyframes) labels.push_back(k.label);
    std::vector<Caption> captions = captionTrack(labels, sequence);
    if (!animation.tracks.captions.empty())
        for (std::size_t j = 0; j < captions.size(); ++j) {
            const auto [text, opacity] =
                timeline::captionAt(animation.tracks.captions, sequence.frames[j].time);
            captions[j] = {text, opacity};
        }
    std::vector<std::optional<text::Font>> fonts(static_cast<std::size_t>(workers));
    std::vector<std::optional<text::Font>> annotationFonts(fonts.size());
    Annotations annotations = settings.overlay.annotations;
    annotations.bottomMargin = overlayBottomRows(settings.overlay, render.width, render.height);
    std::atomic<int> reused{0};

    const FrameMaker make = [&](int j, int w) {
        const timeline::Frame& f = sequence.frames[static_cast<std::size_t>(j)];
        Image image;
        if (reusable && f.image.width == render.width && f.image.height == render.height) {
            image = f.image;
            ++reused;
        } else if (settings.cacheOnly) {
            auto cached = renderer.load(f.tf, f.camera, f.clipping);
            if (!cached)
                throw InputError(
                    cacheDir.string(),
                    "frame " + std::to_string(j) + " is missing or damaged in the frame cache");
            image = std::move(*cached);
        } else {
            image = renderer.render(f.tf, f.camera, f.clipping);
        }
        if (settings.overlay.captions) {
            auto& font = fonts[static_cast<std::size_t>(w)];
            if (!font) font.emplace(captionFontHeight(image.height));
            drawCaption(image, captions[static_cast<std::size_t>(j)], *font);
        }
        if (annotations.any()) {  // for this frame's camera: a moving one keeps them right
            auto& font = annotationFonts[static_cast<std::size_t>(w)];
            if (!font) font.emplace(annotationFontHeight(image.width, image.height));
            drawAnnotations(image, volume.volume(), f.camera, annotations, *font);
        }
        return image;
    };
    PipelineOptions pipeline = settings.pipeline;
    pipeline.workers = workers;
    pipeline.progressBar = settings.overlay.progressBar;
    ExportStats stats;
    stats.framesWritten = encodeFrames(count, make, durations, out, encoder, pipeline);
    stats.frames = count;
    stats.rendered = renderer.rendered();
    stats.cacheHits = renderer.cacheHits();
    stats.reused = reused;
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

}  // namespace tfs::video
