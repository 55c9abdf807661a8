#include "av_scaler.h"

extern "C" {
#include <libavutil/frame.h>
#include <libswscale/swscale.h>
}

#include "tfs/core/error.h"

namespace tfs::video {

AvScaler::AvScaler(int width, int height, AVPixelFormat src, AVPixelFormat dst, AVColorSpace matrix,
                   bool fullRangeYuv)
    : height_(height) {
    // Bicubic like the ffmpeg command line's automatic conversion (it only affects the chroma
    // subsampling here, sizes are equal); accurate rounding keeps flat areas free of bias.
    ctx_ = sws_getContext(width, height, src, width, height, dst,
                          SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr,
                          nullptr);
    if (!ctx_) throw Error("creating a pixel format converter: unsupported formats");
    const int spc = matrix == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_ITU601;
    const int* yuv = sws_getCoefficients(spc);
    const bool rgbToYuv = src == AV_PIX_FMT_RGB24;
    // Returns -1 for formats without colour details (PAL8, RGB): nothing to set then.
    sws_setColorspaceDetails(ctx_, rgbToYuv ? sws_getCoefficients(SWS_CS_DEFAULT) : yuv,
                             rgbToYuv ? 1 : fullRangeYuv,
                             rgbToYuv ? yuv : sws_getCoefficients(SWS_CS_DEFAULT),
                             rgbToYuv ? fullRangeYuv : 1, 0, 1 << 16, 1 << 16);
}

AvScaler::~AvScaler() { sws_freeContext(ctx_); }

void AvScaler::fromRgb(const std::uint8_t* rgb, int stride, AVFrame* dst) {
    const std::uint8_t* src[1] = {rgb};
    const int srcStride[1] = {stride};
    sws_scale(ctx_, src, srcStride, 0, height_, dst->data, dst->linesize);
}

void AvScaler::toRgb(const AVFrame* src, std::uint8_t* rgb, int stride) {
    std::uint8_t* dst[1] = {rgb};
    const int dstStride[1] = {stride};
    sws_scale(ctx_, src->data, src->linesize, 0, height_, dst, dstStride);
}

}  // namespace tfs::video
