#pragma once
// What VideoEncoder hands its frames to once the timing is decided: a libav muxer (mp4, mov,
// webm, gif) or a folder of PNGs. Private to the export library.
#include <cstdint>
#include <filesystem>
#include <memory>

#include "tfs/core/image.h"
#include "tfs/export/video_encoder.h"

namespace tfs::video {

/// Timestamps count ticks of num/den seconds.
struct TimeBase {
    int num = 1, den = 1;
};

class FrameSink {
  public:
    virtual ~FrameSink() = default;
    /// Writes `count` copies of `frame`, the first at `pts`, each lasting `duration` ticks.
    /// Throws Error from libav or the file system.
    virtual void write(const Image& frame, std::int64_t pts, std::int64_t duration, int count) = 0;
    /// Flushes everything into the temporary output. Throws Error.
    virtual void finish() = 0;
};

/// The muxer is chosen from `finalPath`'s extension when it can hold the codec (else the
/// codec's default container), never from `tmpPath`. Throws Error when libav refuses.
std::unique_ptr<FrameSink> makeLibavSink(const std::filesystem::path& tmpPath,
                                         const std::filesystem::path& finalPath,
                                         const EncoderSettings& settings, TimeBase timeBase);

/// frame_00000.png, ... and durations.json in the existing folder `folder`.
std::unique_ptr<FrameSink> makePngSequenceSink(const std::filesystem::path& folder,
                                               const EncoderSettings& settings, TimeBase timeBase);

/// The time base of the timestamps: 1/fps (as a rational) for constant frame rate; for vfr a
/// fine one, 1/90000, or 1/100 for GIF whose delays count centiseconds.
TimeBase encoderTimeBase(const EncoderSettings& settings);

}  // namespace tfs::video
