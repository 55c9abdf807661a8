#pragma once
// Reading videos back (what the encoder wrote, or any file FFmpeg reads): stream facts and the
// decoded frames as RGB. Used by the tests and by `tfs` to check an export. No libav types.
#include <filesystem>
#include <string>
#include <vector>

#include "tfs/core/image.h"

namespace tfs::video {

struct VideoInfo {
    std::string container;    ///< "mp4", "mov", "webm", "matroska", "gif", "png-sequence", ...
    std::string codec;        ///< libav's name: "h264", "hevc", "vp9", "prores", "gif", "png"
    std::string pixelFormat;  ///< e.g. "yuv420p", "yuv422p10le", "rgb24"
    int width = 0, height = 0;
    int frames = 0;         ///< counted from the packets (each holds one frame in these formats)
    double duration = 0.0;  ///< seconds from the first frame's start to the last one's end
    double fps = 0.0;       ///< average frame rate: frames / duration
    std::string codecTag;   ///< the container's fourcc, e.g. "avc1", "hvc1", "apch"; "" if none
};

/// Stream facts of the first video stream of a file, or of a PNG sequence folder (with its
/// durations.json). Throws InputError naming the path when missing, corrupt or without video.
VideoInfo probeVideo(const std::filesystem::path& path);

/// Each frame's start in seconds from the first frame's, in presentation order (from the
/// packets' timestamps; a PNG sequence's from its durations.json). Throws InputError like
/// probeVideo().
std::vector<double> frameTimes(const std::filesystem::path& path);

/// Decodes up to `maxFrames` frames (-1: all) to RGB, in presentation order. Throws InputError
/// naming the path when missing or corrupt.
std::vector<Image> decodeFrames(const std::filesystem::path& path, int maxFrames = -1);

}  // namespace tfs::video
