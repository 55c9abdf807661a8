// Encoding and muxing through libavcodec/libavformat: the codec settings of each target, the
// RGB -> YUV conversion (with edge padding to even sizes) and the GIF palette path.
#include <algorithm>
#include <cstring>
#include <map>
#include <optional>
#include <string>

#include "av_codec.h"
#include "av_error.h"
#include "av_format.h"
#include "av_frame.h"
#include "av_packet.h"
#include "av_scaler.h"
#include "encoder_sink.h"
#include "gif_palette.h"
#include "tfs/core/error.h"

extern "C" {
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
}

namespace tfs::video {
namespace {

struct Target {
    const char* encoder;
    const char* container;  // the default muxer
    AVPixelFormat pixelFormat;
    bool evenWidth, evenHeight;  // chroma subsampling needs these even
};

Target targetOf(Codec codec) {
    switch (codec) {
        case Codec::H264:
            return {"libx264", "mp4", AV_PIX_FMT_YUV420P, true, true};
        case Codec::H265:
            return {"libx265", "mp4", AV_PIX_FMT_YUV420P, true, true};
        case Codec::VP9:
            return {"libvpx-vp9", "webm", AV_PIX_FMT_YUV420P, true, true};
        case Codec::ProRes:
            return {"prores_ks", "mov", AV_PIX_FMT_YUV422P10LE, true, false};
        case Codec::Gif:
            return {"gif", "gif", AV_PIX_FMT_PAL8, false, false};
        case Codec::PngSequence:
            break;
    }
    throw Error("a PNG sequence is not written through libav");
}

// The muxer for `finalPath`: its extension's when that container takes the codec, else the
// codec's usual one. The temporary name never decides (".tmp-1234" means nothing to libav).
std::string containerFor(const std::filesystem::path& finalPath, const Target& target,
                         AVCodecID codecId) {
    const std::string name = finalPath.filename().string();
    const AVOutputFormat* guess = av_guess_format(nullptr, name.c_str(), nullptr);
    if (guess && avformat_query_codec(guess, codecId, FF_COMPLIANCE_NORMAL) == 1)
        return guess->name;
    return target.container;
}

// `frame` grown to width x height by repeating its last column and row.
Image padWithEdges(const Image& frame, int width, int height) {
    Image out(width, height);
    for (int y = 0; y < height; ++y) {
        const int sy = std::min(y, frame.height - 1);
        std::memcpy(out.pixel(0, y), frame.pixel(0, sy), static_cast<std::size_t>(frame.width) * 3);
        for (int x = frame.width; x < width; ++x)
            std::memcpy(out.pixel(x, y), frame.pixel(frame.width - 1, sy), 3);
    }
    return out;
}

class LibavSink : public FrameSink {
  public:
    LibavSink(const std::filesystem::path& tmpPath, const std::filesystem::path& finalPath,
              const EncoderSettings& s, TimeBase tb)
        : target_(targetOf(s.codec)),
          codec_(AvCodecContext::encoder(target_.encoder)),
          format_(containerFor(finalPath, target_, codec_->codec_id), tmpPath),
          frame_(target_.pixelFormat, s.width + (target_.evenWidth ? s.width % 2 : 0),
                 s.height + (target_.evenHeight ? s.height % 2 : 0)),
          gif_(s.codec == Codec::Gif) {
        // libav's default level prints every encoder's statistics to stderr; keep errors only,
        // unless the program chose a level itself.
        if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
        AVCodecContext* c = codec_.get();
        c->width = frame_->width;
        c->height = frame_->height;
        c->pix_fmt = target_.pixelFormat;
        c->time_base = AVRational{tb.num, tb.den};
        c->framerate = av_d2q(s.fps, 1'001'000);
        c->thread_count = s.threads;
        if (!gif_) {
            // Tagged BT.709 limited range, which is what the converter writes and what browsers
            // and QuickTime assume for untagged HD anyway.
            c->colorspace = AVCOL_SPC_BT709;
            c->color_primaries = AVCOL_PRI_BT709;
            c->color_trc = AVCOL_TRC_BT709;
            c->color_range = AVCOL_RANGE_MPEG;
            scaler_.emplace(c->width, c->height, AV_PIX_FMT_RGB24, target_.pixelFormat,
                            AVCOL_SPC_BT709, false);
        }
        configureCodec(s);
        if (format_->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        codec_.open();
        stream_ = avformat_new_stream(format_.get(), nullptr);
        if (!stream_) throw Error("adding a video stream: out of memory");
        avCheck(avcodec_parameters_from_context(stream_->codecpar, c), "setting the stream up");
        stream_->time_base = c->time_base;
        if (!s.vfr) stream_->avg_frame_rate = c->framerate;
        // Apple's players only take HEVC in mp4/mov under the hvc1 tag (libav's default: hev1).
        if (s.codec == Codec::H265) stream_->codecpar->codec_tag = MKTAG('h', 'v', 'c', '1');
        const std::string name = format_->oformat->name;
        // The index at the front, so the video plays while it loads (browsers, PowerPoint).
        const bool isMov = name == "mp4" || name == "mov" || name == "ipod";
        format_.writeHeader(isMov ? "movflags=+faststart" : "");
    }

    void write(const Image& frame, std::int64_t pts, std::int64_t duration, int count) override {
        if (gif_) {
            held_.push_back({frame, pts, duration, count});
            return;
        }
        avCheck(av_frame_make_writable(frame_.get()), "preparing a video frame");
        if (frame.width == frame_->width && frame.height == frame_->height) {
            scaler_->fromRgb(frame.rgb.data(), frame.width * 3, frame_.get());
        } else {
            const Image padded = padWithEdges(frame, frame_->width, frame_->height);
            scaler_->fromRgb(padded.rgb.data(), padded.width * 3, frame_.get());
        }
        send(pts, duration, count);
    }

    void finish() override {
        if (gif_) {
            writeGif();
            // FFmpeg 5.1's GIF muxer gives the last frame the previous frame's delay unless
            // told otherwise.
            const AVRational tb = codec_->time_base;
            const std::int64_t delay = av_rescale_q(lastEnd_, tb, stream_->time_base) -
                                       av_rescale_q(lastPts_, tb, stream_->time_base);
            avCheck(av_opt_set_int(format_->priv_data, "final_delay", delay, 0),
                    "setting the GIF's last delay");
        }
        encode(nullptr);
        format_.close();
    }

  private:
    struct Held {
        Image frame;
        std::int64_t pts, duration;
        int count;
    };

    void configureCodec(const EncoderSettings& s) {
        switch (s.codec) {
            case Codec::H264:
                codec_.setOption("crf", std::to_string(s.crf));
                codec_.setOption("preset", s.preset);
                break;
            case Codec::H265:
                codec_.setOption("crf", std::to_string(s.crf));
                codec_.setOption("preset", s.preset);
                codec_.setOption("x265-params", "log-level=error");
                break;
            case Codec::VP9:
                // Constant quality: vp9 only honours crf when the target bit rate is 0.
                codec_->bit_rate = 0;
                codec_.setOption("crf", std::to_string(s.crf));
                codec_.setOption("row-mt", "1");
                codec_.setOption("cpu-used", "4");
                break;
            case Codec::ProRes:
                codec_.setOption("profile", "hq");
                codec_.setOption("vendor", "apl0");
                break;
            case Codec::Gif:
            case Codec::PngSequence:
                break;
        }
    }

    void send(std::int64_t pts, std::int64_t duration, int count) {
        for (int k = 0; k < count; ++k) {
            frame_->pts = pts + k * duration;
            durations_[frame_->pts] = duration;
            lastPts_ = frame_->pts;
            lastEnd_ = frame_->pts + duration;
            encode(frame_.get());
        }
    }

    // Sends a frame (nullptr: flush) and muxes whatever packets come out.
    void encode(const AVFrame* frame) {
        avCheck(avcodec_send_frame(codec_.get(), frame), "encoding a frame");
        for (;;) {
            const int ret = avcodec_receive_packet(codec_.get(), packet_.get());
            if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
            avCheck(ret, "encoding a frame");
            // Encoders like libx264 leave the duration unset; the muxers need it for the last
            // frame and for variable frame rates.
            const auto it = durations_.find(packet_->pts);
            if (it != durations_.end()) {
                if (packet_->duration <= 0) packet_->duration = it->second;
                durations_.erase(it);
            }
            av_packet_rescale_ts(packet_.get(), codec_->time_base, stream_->time_base);
            packet_->stream_index = stream_->index;
            avCheck(av_interleaved_write_frame(format_.get(), packet_.get()),
                    std::string("writing the ") + format_->oformat->name + " file");
        }
    }

    // One palette for the whole animation, so colours stay put from frame to frame.
    void writeGif() {
        std::vector<const Image*> frames;
        for (const Held& h : held_) frames.push_back(&h.frame);
        const Palette palette = medianCutPalette(frames);
        for (Held& h : held_) {
            avCheck(av_frame_make_writable(frame_.get()), "preparing a GIF frame");
            ditherToPalette(h.frame, palette, frame_->data[0], frame_->linesize[0]);
            auto* argb = reinterpret_cast<std::uint32_t*>(frame_->data[1]);
            for (int i = 0; i < 256; ++i) {
                const auto& c = palette.colors[std::min<std::size_t>(i, palette.colors.size() - 1)];
                argb[i] =
                    0xFF000000u | (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
            }
            send(h.pts, h.duration, h.count);
            h.frame = Image();  // memory back as we go
        }
    }

    Target target_;
    AvCodecContext codec_;
    AvOutputFormat format_;
    AvFrame frame_;
    AvPacket packet_;
    std::optional<AvScaler> scaler_;
    AVStream* stream_ = nullptr;  // owned by format_
    bool gif_;
    std::vector<Held> held_;  // GIF only: the palette needs every frame first
    std::map<std::int64_t, std::int64_t> durations_;  // by pts, until the packet comes out
    std::int64_t lastPts_ = 0, lastEnd_ = 0;          // of the latest frame sent
};

}  // namespace

std::unique_ptr<FrameSink> makeLibavSink(const std::filesystem::path& tmpPath,
                                         const std::filesystem::path& finalPath,
                                         const EncoderSettings& settings, TimeBase timeBase) {
    return std::make_unique<LibavSink>(tmpPath, finalPath, settings, timeBase);
}

}  // namespace tfs::video
