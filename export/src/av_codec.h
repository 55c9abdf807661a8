#pragma once
// Move-only owner of an AVCodecContext (an encoder or a decoder).
extern "C" {
#include <libavcodec/avcodec.h>
}

#include <string>
#include <utility>

namespace tfs::video {

class AvCodecContext {
  public:
    /// An unopened context for the encoder named `encoderName` (e.g. "libx264"). Throws Error
    /// when this FFmpeg build lacks it.
    static AvCodecContext encoder(const std::string& encoderName);
    /// An unopened decoder context set up from a stream's parameters. Throws Error.
    static AvCodecContext decoder(const AVCodecParameters& par);

    ~AvCodecContext() { avcodec_free_context(&ctx_); }
    AvCodecContext(AvCodecContext&& o) noexcept : ctx_(std::exchange(o.ctx_, nullptr)) {}
    AvCodecContext& operator=(AvCodecContext&& o) noexcept {
        std::swap(ctx_, o.ctx_);
        return *this;
    }
    AvCodecContext(const AvCodecContext&) = delete;
    AvCodecContext& operator=(const AvCodecContext&) = delete;

    AVCodecContext* get() const { return ctx_; }
    AVCodecContext* operator->() const { return ctx_; }
    /// Sets a private option of the codec (e.g. "crf"). Throws Error naming it when refused.
    void setOption(const char* name, const std::string& value);
    /// avcodec_open2. Throws Error naming the codec.
    void open();

  private:
    explicit AvCodecContext(AVCodecContext* ctx) : ctx_(ctx) {}
    AVCodecContext* ctx_;
};

}  // namespace tfs::video
