#pragma once
// Encoding RGB frames into a video file (or a PNG sequence) with FFmpeg's libraries. The header
// exposes no libav type; the wrappers live in export/src.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tfs/core/image.h"

namespace tfs::video {

enum class Codec { H264, H265, VP9, ProRes, Gif, PngSequence };

/// "h264", "h265", "vp9", "prores", "gif", "png". Throws InputError naming `what` otherwise.
Codec parseCodec(const std::string& name, const std::string& what);
const char* toString(Codec codec);
/// ".mp4", ".mp4", ".webm", ".mov", ".gif", "" (a PNG sequence is a folder).
const char* defaultExtension(Codec codec);

struct EncoderSettings {
    Codec codec = Codec::H264;
    int width = 0, height = 0;      ///< of the frames given to add()
    double fps = 30.0;              ///< constant frame rate, or the time base's rate with vfr
    int crf = 18;                   ///< quality for h264, h265 and vp9 (lower = better)
    std::string preset = "medium";  ///< x264/x265 speed preset
    /// Variable frame rate: one encoded frame per add() with its own duration (mp4, mov, webm);
    /// false = constant frame rate with frames repeated to match the durations.
    bool vfr = false;
    int threads = 0;  ///< encoder threads; 0 = libav's choice
};

/// CFR repeat counts for frames shown for `seconds` each at `fps`: rounding with the error carried
/// forward, so the counts sum to round(total * fps) and every prefix is within half a frame of its
/// exact time. A frame much shorter than a period may get 0 (it is skipped).
std::vector<int> frameRepeats(const std::vector<double>& seconds, double fps);

/// Writes one video. The output goes to a temporary file beside `path`, renamed onto `path` by
/// finish(); an encoder destroyed before finish() (an error, a cancel) removes its temporary
/// file, so no broken file ever appears under the final name. The container follows the path's
/// extension when it can hold the codec (".mov", ".mkv", ...), else the codec's default one; mp4
/// and mov get +faststart. A PNG sequence's path is a folder: frame_00000.png, ... and
/// durations.json (fps and each file's seconds), built in a temporary folder and renamed.
class VideoEncoder {
  public:
    /// Odd sizes are padded for the codecs whose chroma is subsampled: h264, h265 and vp9
    /// (4:2:0) to even width and height, prores (4:2:2) to even width, by repeating the last
    /// column and row; the file is then 1 px larger than the frames. GIF holds every distinct
    /// frame in memory until finish(), since its one palette is built from all of them.
    /// Throws InputError naming the path: folder missing or unwritable, size <= 0, fps <= 0,
    /// crf out of range (0..51; vp9 0..63) or an unknown x264/x265 preset,
    /// a PNG sequence's folder that exists and holds other files; EnvironmentError (an
    /// InputError) naming the path when the codec is not in this FFmpeg build or the file
    /// system refuses; Error with av_strerror's text when libav refuses otherwise.
    VideoEncoder(const std::filesystem::path& path, const EncoderSettings& settings);
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    /// Adds a frame shown for `seconds`. Throws InputError when the frame's size differs from
    /// the settings; EnvironmentError naming the path when the file system refuses (a full
    /// disk, a quota, an I/O error); Error from libav otherwise.
    void add(const Image& frame, double seconds);
    /// Flushes the encoder, writes the trailer and renames into place. Throws InputError for zero
    /// frames ("no frames to encode"), EnvironmentError and Error as add().
    void finish();
    /// Encoded frames so far (after repetition).
    [[nodiscard]] int framesWritten() const;

  private:
    void addFrame(const Image& frame, double seconds);
    void finishFile();
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace tfs::video
