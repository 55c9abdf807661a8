#pragma once
// Move-only owner of a SwsContext converting frames between pixel formats (same size).
extern "C" {
#include <libavutil/pixfmt.h>
}

#include <cstdint>
#include <utility>

struct SwsContext;
struct AVFrame;

namespace tfs::video {

class AvScaler {
  public:
    /// A converter from `src` to `dst`, one of them RGB24 (full range); `matrix` (BT.709 or
    /// BT.601) and `fullRangeYuv` describe the YUV side. Throws Error for unsupported formats.
    AvScaler(int width, int height, AVPixelFormat src, AVPixelFormat dst, AVColorSpace matrix,
             bool fullRangeYuv);
    ~AvScaler();
    AvScaler(AvScaler&& o) noexcept : ctx_(std::exchange(o.ctx_, nullptr)), height_(o.height_) {}
    AvScaler& operator=(AvScaler&& o) noexcept {
        std::swap(ctx_, o.ctx_);
        std::swap(height_, o.height_);
        return *this;
    }
    AvScaler(const AvScaler&) = delete;
    AvScaler& operator=(const AvScaler&) = delete;

    /// Packed RGB24 rows -> the planes of `dst` (allocated, writable).
    void fromRgb(const std::uint8_t* rgb, int stride, AVFrame* dst);
    /// The planes of `src` -> packed RGB24 rows.
    void toRgb(const AVFrame* src, std::uint8_t* rgb, int stride);

  private:
    SwsContext* ctx_;
    int height_;
};

}  // namespace tfs::video
