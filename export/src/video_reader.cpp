#include "tfs/export/video_reader.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "av_codec.h"
#include "av_error.h"
#include "av_format.h"
#include "av_frame.h"
#include "av_packet.h"
#include "av_scaler.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/core/json_error.h"

extern "C" {
#include <libavutil/pixdesc.h>
}

namespace tfs::video {
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> pngFrames(const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("frame_", 0) == 0 && e.path().extension() == ".png")
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(folder.string(), "no frame_*.png in the folder");
    return files;
}

VideoInfo probePngSequence(const fs::path& folder) {
    const auto files = pngFrames(folder);
    const Image first = readPng(files.front());
    VideoInfo info{"png-sequence",
                   "png",
                   "rgb24",
                   first.width,
                   first.height,
                   static_cast<int>(files.size()),
                   0.0,
                   0.0};
    if (fs::exists(folder / "durations.json")) {
        try {
            const auto doc = nlohmann::json::parse(readFile(folder / "durations.json"));
            for (double d : doc.at("durations")) info.duration += d;
        } catch (const nlohmann::json::exception& e) {
            throw InputError((folder / "durations.json").string(), jsonErrorMessage(e.what()));
        }
    }
    if (info.duration > 0) info.fps = info.frames / info.duration;
    return info;
}

int videoStream(const AvInputFormat& in, const fs::path& path) {
    const int index = av_find_best_stream(in.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index < 0) throw InputError(path.string(), "holds no video stream");
    return index;
}

// The mov demuxer reads mp4 and mov alike and matroska reads webm: tell them apart by the
// brand and the EBML doc type.
std::string containerName(const AvInputFormat& in, const fs::path& path) {
    const std::string name = in->iformat->name;
    if (name.rfind("mov,", 0) == 0) {
        const AVDictionaryEntry* brand = av_dict_get(in->metadata, "major_brand", nullptr, 0);
        return brand && std::string(brand->value).rfind("qt", 0) == 0 ? "mov" : "mp4";
    }
    if (name.rfind("matroska", 0) == 0) {
        std::ifstream file(path, std::ios::binary);
        std::string head(64, '\0');
        file.read(head.data(), static_cast<std::streamsize>(head.size()));
        return head.find("webm") != std::string::npos ? "webm" : "matroska";
    }
    return name.substr(0, name.find(','));
}

// The last frame's duration when its packet has none (webm): up to the container's end, else
// one average frame period.
std::int64_t lastDuration(const AvInputFormat& in, const AVStream& st, std::int64_t lastPts) {
    const std::int64_t start = st.start_time != AV_NOPTS_VALUE ? st.start_time : 0;
    std::int64_t end = AV_NOPTS_VALUE;
    if (st.duration != AV_NOPTS_VALUE && st.duration > 0)
        end = start + st.duration;
    else if (in->duration != AV_NOPTS_VALUE && in->duration > 0)
        end = start + av_rescale_q(in->duration, AV_TIME_BASE_Q, st.time_base);
    if (end != AV_NOPTS_VALUE && end > lastPts) return end - lastPts;
    if (st.avg_frame_rate.num > 0)
        return av_rescale_q(1, av_inv_q(st.avg_frame_rate), st.time_base);
    return 0;
}

// Every packet's (pts, duration) of stream `index`, sorted by pts.
std::vector<std::pair<std::int64_t, std::int64_t>> packetSpans(AvInputFormat& in, int index,
                                                               const fs::path& path) {
    std::vector<std::pair<std::int64_t, std::int64_t>> spans;
    AvPacket packet;
    for (;;) {
        const int ret = av_read_frame(in.get(), packet.get());
        if (ret == AVERROR_EOF) break;
        if (ret < 0) throw InputError(path.string(), "corrupt video: " + avErrorText(ret));
        if (packet->stream_index == index) {
            const std::int64_t pts = packet->pts != AV_NOPTS_VALUE ? packet->pts : packet->dts;
            spans.emplace_back(pts, packet->duration);
        }
        av_packet_unref(packet.get());
    }
    std::sort(spans.begin(), spans.end());
    return spans;
}

std::vector<double> pngSequenceTimes(const fs::path& folder) {
    std::vector<double> times;
    double t = 0.0;
    try {
        const auto doc = nlohmann::json::parse(readFile(folder / "durations.json"));
        for (double d : doc.at("durations")) {
            times.push_back(t);
            t += d;
        }
    } catch (const nlohmann::json::exception& e) {
        throw InputError((folder / "durations.json").string(), jsonErrorMessage(e.what()));
    }
    return times;
}

}  // namespace

std::vector<double> frameTimes(const fs::path& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return pngSequenceTimes(path);
    AvInputFormat in(path);
    const int index = videoStream(in, path);
    const auto spans = packetSpans(in, index, path);
    std::vector<double> times;
    for (const auto& [pts, d] : spans)
        times.push_back(static_cast<double>(pts - spans.front().first) *
                        av_q2d(in->streams[index]->time_base));
    return times;
}

VideoInfo probeVideo(const fs::path& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return probePngSequence(path);
    AvInputFormat in(path);
    const int index = videoStream(in, path);
    const AVStream* st = in->streams[index];
    VideoInfo info;
    info.container = containerName(in, path);
    info.codec = avcodec_get_name(st->codecpar->codec_id);
    const char* pix = av_get_pix_fmt_name(static_cast<AVPixelFormat>(st->codecpar->format));
    info.pixelFormat = pix ? pix : "unknown";
    info.width = st->codecpar->width;
    info.height = st->codecpar->height;
    const std::uint32_t tag = st->codecpar->codec_tag;
    for (int i = 0; i < 4 && tag; ++i) info.codecTag += static_cast<char>(tag >> (8 * i) & 0xFF);
    // Span of the presentation times: the earliest start to the latest end. A packet without a
    // duration (matroska leaves most unset) lasts until the next one starts.
    const auto spans = packetSpans(in, index, path);
    info.frames = static_cast<int>(spans.size());
    if (!spans.empty()) {
        std::int64_t end = std::numeric_limits<std::int64_t>::min();
        for (std::size_t i = 0; i < spans.size(); ++i) {
            std::int64_t d = spans[i].second;
            if (d <= 0 && i + 1 < spans.size()) d = spans[i + 1].first - spans[i].first;
            if (d <= 0 && i + 1 == spans.size()) d = lastDuration(in, *st, spans[i].first);
            end = std::max(end, spans[i].first + d);
        }
        info.duration = static_cast<double>(end - spans.front().first) * av_q2d(st->time_base);
    }
    if (info.duration > 0) info.fps = info.frames / info.duration;
    return info;
}

std::vector<Image> decodeFrames(const fs::path& path, int maxFrames) {
    std::error_code ec;
    std::vector<Image> frames;
    if (fs::is_directory(path, ec)) {
        for (const fs::path& f : pngFrames(path)) {
            if (maxFrames >= 0 && static_cast<int>(frames.size()) >= maxFrames) break;
            frames.push_back(readPng(f));
        }
        return frames;
    }
    AvInputFormat in(path);
    const int index = videoStream(in, path);
    AvCodecContext decoder = AvCodecContext::decoder(*in->streams[index]->codecpar);
    decoder.open();
    AvPacket packet;
    AvFrame frame;
    std::optional<AvScaler> scaler;
    auto full = [&] { return maxFrames >= 0 && static_cast<int>(frames.size()) >= maxFrames; };
    auto drain = [&] {
        for (;;) {
            const int ret = avcodec_receive_frame(decoder.get(), frame.get());
            if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
            if (ret < 0) throw InputError(path.string(), "corrupt video: " + avErrorText(ret));
            if (!full()) {
                if (!scaler)
                    scaler.emplace(
                        frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                        AV_PIX_FMT_RGB24,
                        frame->colorspace == AVCOL_SPC_BT709 ? AVCOL_SPC_BT709 : AVCOL_SPC_BT470BG,
                        frame->color_range == AVCOL_RANGE_JPEG);
                Image image(frame->width, frame->height);
                scaler->toRgb(frame.get(), image.rgb.data(), image.width * 3);
                frames.push_back(std::move(image));
            }
            av_frame_unref(frame.get());
        }
    };
    while (!full()) {
        const int ret = av_read_frame(in.get(), packet.get());
        if (ret == AVERROR_EOF) break;
        if (ret < 0) throw InputError(path.string(), "corrupt video: " + avErrorText(ret));
        if (packet->stream_index == index) {
            const int sent = avcodec_send_packet(decoder.get(), packet.get());
            av_packet_unref(packet.get());
            if (sent < 0) throw InputError(path.string(), "corrupt video: " + avErrorText(sent));
            drain();
        } else {
            av_packet_unref(packet.get());
        }
    }
    if (!full()) {
        avcodec_send_packet(decoder.get(), nullptr);
        drain();
    }
    return frames;
}

}  // namespace tfs::video
