#include "av_codec.h"

extern "C" {
#include <libavutil/opt.h>
}

#include "av_error.h"
#include "tfs/core/error.h"

namespace tfs::video {

AvCodecContext AvCodecContext::encoder(const std::string& encoderName) {
    const AVCodec* codec = avcodec_find_encoder_by_name(encoderName.c_str());
    if (!codec)
        throw EnvironmentError("encoder '" + encoderName +
                               "' is not in this FFmpeg build (install libavcodec with it, or "
                               "choose another codec)");
    AVCodecContext* ctx = avcodec_alloc_context3(codec);
    if (!ctx) throw Error("allocating the " + encoderName + " encoder: out of memory");
    return AvCodecContext(ctx);
}

AvCodecContext AvCodecContext::decoder(const AVCodecParameters& par) {
    const AVCodec* codec = avcodec_find_decoder(par.codec_id);
    if (!codec) throw Error(std::string("no decoder for '") + avcodec_get_name(par.codec_id) + "'");
    AvCodecContext ctx(avcodec_alloc_context3(codec));
    if (!ctx.get()) throw Error("allocating a decoder: out of memory");
    avCheck(avcodec_parameters_to_context(ctx.get(), &par), "setting up the decoder");
    return ctx;
}

void AvCodecContext::setOption(const char* name, const std::string& value) {
    avCheck(av_opt_set(ctx_, name, value.c_str(), AV_OPT_SEARCH_CHILDREN),
            std::string("setting ") + ctx_->codec->name + " option " + name + "=" + value);
}

void AvCodecContext::open() {
    avCheck(avcodec_open2(ctx_, ctx_->codec, nullptr),
            std::string("opening the ") + ctx_->codec->name + " codec");
}

}  // namespace tfs::video
