// The encoder's timing (frame repetition for constant frame rate, fine timestamps for variable)
// and its output handling: a temporary file or folder beside the target, renamed at finish().
#include "tfs/export/video_encoder.h"

#include <unistd.h>

extern "C" {
#include <libavutil/rational.h>
}

#include <cmath>
#include <random>
#include <system_error>

#include "encoder_sink.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"

namespace tfs::video {
namespace fs = std::filesystem;

namespace {

struct CodecName {
    Codec codec;
    const char* name;
    const char* extension;
};
constexpr CodecName kCodecs[] = {
    {Codec::H264, "h264", ".mp4"}, {Codec::H265, "h265", ".mp4"},
    {Codec::VP9, "vp9", ".webm"},  {Codec::ProRes, "prores", ".mov"},
    {Codec::Gif, "gif", ".gif"},   {Codec::PngSequence, "png", ""},
};

// ".<name>.tmp-<pid>-<random>" beside `path`: the same file system, so the final rename is
// atomic; the process id lets a later run tell a dead process's leftover from a live export.
fs::path temporaryBeside(const fs::path& path) {
    std::random_device rd;
    std::string name = ".";
    name += path.filename().string();
    name += ".tmp-";
    name += std::to_string(getpid());
    name += "-";
    name += std::to_string(rd() % 1'000'000);
    return (path.parent_path().empty() ? fs::path(".") : path.parent_path()) / name;
}

// A PNG sequence may replace only a folder that holds nothing but an earlier sequence.
bool isPngSequenceFolder(const fs::path& folder) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        const bool frame = name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png";
        if (!frame && name != "durations.json") return false;
    }
    return !ec;
}

// x264 and x265 share these names; libav would only fail later, with a vaguer message.
void checkQuality(const fs::path& path, const EncoderSettings& s) {
    if (s.codec != Codec::H264 && s.codec != Codec::H265 && s.codec != Codec::VP9) return;
    const int maxCrf = s.codec == Codec::VP9 ? 63 : 51;
    if (s.crf < 0 || s.crf > maxCrf)
        throw InputError(path.string(), "crf " + std::to_string(s.crf) + " is outside 0.." +
                                            std::to_string(maxCrf) + " for " + toString(s.codec));
    if (s.codec == Codec::VP9) return;
    for (const char* p : {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow",
                          "slower", "veryslow", "placebo"})
        if (s.preset == p) return;
    throw InputError(path.string(), "unknown preset '" + s.preset +
                                        "' (ultrafast, superfast, veryfast, faster, fast, "
                                        "medium, slow, slower, veryslow, placebo)");
}

void checkPngSequenceTarget(const fs::path& path) {
    std::error_code ec;
    const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    if (!fs::is_directory(parent, ec))
        throw InputError(path.string(), "cannot write: '" + parent.string() + "' does not exist");
    if (fs::exists(path, ec) && (!fs::is_directory(path, ec) || !isPngSequenceFolder(path)))
        throw InputError(path.string(),
                         "cannot write a PNG sequence: exists and is not one (not replaced)");
}

}  // namespace

Codec parseCodec(const std::string& name, const std::string& what) {
    for (const CodecName& c : kCodecs)
        if (name == c.name) return c.codec;
    throw InputError(what, "unknown codec '" + name + "' (h264, h265, vp9, prores, gif, png)");
}

const char* toString(Codec codec) {
    for (const CodecName& c : kCodecs)
        if (c.codec == codec) return c.name;
    return "?";
}

const char* defaultExtension(Codec codec) {
    for (const CodecName& c : kCodecs)
        if (c.codec == codec) return c.extension;
    return "";
}

std::vector<int> frameRepeats(const std::vector<double>& seconds, double fps) {
    // Rounding the running total (not each duration) carries every frame's rounding error into
    // the next: prefixes stay within half a period of their exact time and the total is exact.
    std::vector<int> repeats;
    repeats.reserve(seconds.size());
    double total = 0.0;
    long long shown = 0;
    for (double s : seconds) {
        total += s;
        const long long upTo = std::llround(total * fps);
        repeats.push_back(static_cast<int>(upTo - shown));
        shown = upTo;
    }
    return repeats;
}

TimeBase encoderTimeBase(const EncoderSettings& s) {
    if (s.vfr) return s.codec == Codec::Gif ? TimeBase{1, 100} : TimeBase{1, 90000};
    const AVRational rate = av_d2q(s.fps, 1'001'000);
    return {rate.den, rate.num};
}

struct VideoEncoder::Impl {
    fs::path path, tmp;
    EncoderSettings settings;
    TimeBase timeBase;
    std::unique_ptr<FrameSink> sink;
    double total = 0.0;   // seconds added so far
    long long ticks = 0;  // end of the last written frame, in timeBase units (vfr)
    long long shown = 0;  // frames written (cfr: round(total * fps))
    bool finished = false;

    ~Impl() {
        sink.reset();  // closes the file before it is removed
        if (!finished) {
            std::error_code ignored;
            fs::remove_all(tmp, ignored);
        }
    }
};

namespace {

// libav's messages say what failed ("writing the mp4 header: No space left on device"); the
// user also needs to know which file.
template <typename F>
void namingThePath(const fs::path& path, F&& step) {
    try {
        step();
    } catch (const EnvironmentError& e) {
        throw EnvironmentError(path.string(), e.what());
    }
}

}  // namespace

VideoEncoder::VideoEncoder(const fs::path& path, const EncoderSettings& s)
    : impl_(std::make_unique<Impl>()) {
    if (!(s.fps > 0.0) || !std::isfinite(s.fps))
        throw InputError(path.string(), "frame rate must be > 0, got " + std::to_string(s.fps));
    if (s.width <= 0 || s.height <= 0)
        throw InputError(path.string(), "frame size must be positive, got " +
                                            std::to_string(s.width) + "x" +
                                            std::to_string(s.height));
    checkQuality(path, s);
    impl_->path = path;
    impl_->settings = s;
    impl_->timeBase = encoderTimeBase(s);
    impl_->tmp = temporaryBeside(path);
    if (s.codec == Codec::PngSequence) {
        checkPngSequenceTarget(path);
        std::error_code ec;
        if (!fs::create_directory(impl_->tmp, ec))
            throw InputError(path.string(), "cannot write: folder is not writable");
        impl_->sink = makePngSequenceSink(impl_->tmp, s, impl_->timeBase);
    } else {
        checkWritable(path);  // InputError naming the path, before any encoding
        // On failure the Impl's destructor removes whatever the muxer created.
        namingThePath(path,
                      [&] { impl_->sink = makeLibavSink(impl_->tmp, path, s, impl_->timeBase); });
    }
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::add(const Image& frame, double seconds) {
    namingThePath(impl_->path, [&] { addFrame(frame, seconds); });
}

void VideoEncoder::addFrame(const Image& frame, double seconds) {
    Impl& m = *impl_;
    if (!m.sink) throw Error(m.path.string() + ": frame added after finish()");
    if (frame.width != m.settings.width || frame.height != m.settings.height)
        throw InputError(m.path.string(), "frame is " + std::to_string(frame.width) + "x" +
                                              std::to_string(frame.height) + ", the video is " +
                                              std::to_string(m.settings.width) + "x" +
                                              std::to_string(m.settings.height));
    if (!(seconds >= 0.0) || !std::isfinite(seconds))
        throw InputError(m.path.string(), "frame duration must be >= 0 seconds");
    m.total += seconds;
    if (m.settings.vfr) {
        const long long end =
            std::llround(m.total * m.timeBase.den / static_cast<double>(m.timeBase.num));
        if (end > m.ticks) {
            m.sink->write(frame, m.ticks, end - m.ticks, 1);
            ++m.shown;
        }
        m.ticks = std::max(m.ticks, end);
    } else {
        // The same running rounding as frameRepeats().
        const long long upTo = std::llround(m.total * m.settings.fps);
        if (upTo > m.shown) m.sink->write(frame, m.shown, 1, static_cast<int>(upTo - m.shown));
        m.shown = std::max(m.shown, upTo);
    }
}

void VideoEncoder::finish() {
    namingThePath(impl_->path, [&] { finishFile(); });
}

void VideoEncoder::finishFile() {
    Impl& m = *impl_;
    if (!m.sink) throw Error(m.path.string() + ": finish() called twice");
    if (m.shown == 0) throw InputError(m.path.string(), "no frames to encode");
    m.sink->finish();
    m.sink.reset();
    std::error_code ec;
    if (m.settings.codec == Codec::PngSequence && fs::is_directory(m.path, ec)) {
        // rename() cannot replace a non-empty folder: move the old one aside first.
        const fs::path old = temporaryBeside(m.path);
        fs::rename(m.path, old, ec);
        if (!ec) fs::rename(m.tmp, m.path, ec);
        std::error_code ignored;
        if (ec) fs::rename(old, m.path, ignored);
        fs::remove_all(old, ignored);
    } else {
        fs::rename(m.tmp, m.path, ec);
    }
    if (ec) throw InputError(m.path.string(), "cannot move the video into place: " + ec.message());
    m.finished = true;
}

int VideoEncoder::framesWritten() const { return static_cast<int>(impl_->shown); }

}  // namespace tfs::video
