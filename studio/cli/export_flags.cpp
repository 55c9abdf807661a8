#include "export_flags.h"

#include <filesystem>
#include <sstream>

#include "cli_common.h"
#include "tfs/core/error.h"

namespace tfs::cli {

void ExportFlags::add(CLI::App& sub) {
    sub.add_option("--codec", codec,
                   "h264, h265, vp9, prores, gif or png (default: from the extension, else h264)");
    sub.add_option("--crf", crf, "Quality for h264/h265/vp9, lower is better (default 18)");
    sub.add_option("--preset", preset, "x264/x265 speed preset (default medium)");
    sub.add_option("--fps", fps,
                   "Video frame rate (default: the project's fps; timing stays the project's)");
    sub.add_option("--size", size,
                   "Export size N, WxH or 1080p, 720p, square-1080, 4k (default: the project's)");
    sub.add_flag("--vfr", vfr, "Variable frame rate: one encoded frame per frame");
    sub.add_flag("--captions", captions, "Burn in each keyframe's label");
    sub.add_flag("--progress-bar", progressBar, "A thin timeline bar along the bottom");
    annotations.add(sub);
}

video::EncoderSettings ExportFlags::encoder(const std::string& out) const {
    annotations.check();
    video::EncoderSettings enc;
    if (!codec.empty()) {
        enc.codec = video::parseCodec(codec, "--codec");
    } else {
        const std::string ext = std::filesystem::path(out).extension().string();
        enc.codec = ext == ".webm"  ? video::Codec::VP9
                    : ext == ".mov" ? video::Codec::ProRes
                    : ext == ".gif" ? video::Codec::Gif
                                    : video::Codec::H264;
    }
    if (!size.empty()) std::tie(enc.width, enc.height) = parseSize(size);
    if (crf) {
        if (*crf < 0 || *crf > 63) throw InputError("--crf", "must be in 0..63");
        enc.crf = *crf;
    }
    if (fps && !(*fps > 0 && *fps <= 240)) throw InputError("--fps", "must be in (0, 240]");
    enc.fps = fps.value_or(0.0);
    enc.preset = preset;
    enc.vfr = vfr;
    return enc;
}

std::vector<std::string> ExportFlags::args() const {
    std::vector<std::string> a;
    auto number = [](double v) {
        std::ostringstream o;
        o.precision(17);
        o << v;
        return o.str();
    };
    if (!codec.empty()) a.insert(a.end(), {"--codec", codec});
    if (crf) a.insert(a.end(), {"--crf", std::to_string(*crf)});
    a.insert(a.end(), {"--preset", preset});
    if (fps) a.insert(a.end(), {"--fps", number(*fps)});
    if (!size.empty()) a.insert(a.end(), {"--size", size});
    if (vfr) a.emplace_back("--vfr");
    if (captions) a.emplace_back("--captions");
    if (progressBar) a.emplace_back("--progress-bar");
    const std::vector<std::string> more = annotations.args();
    a.insert(a.end(), more.begin(), more.end());
    return a;
}

}  // namespace tfs::cli
