#pragma once
// Move-only owner of an AVFrame.
extern "C" {
#include <libavutil/frame.h>
}

#include <utility>

#include "av_error.h"
#include "tfs/core/error.h"

namespace tfs::video {

class AvFrame {
  public:
    AvFrame() : frame_(av_frame_alloc()) {
        if (!frame_) throw Error("allocating a video frame: out of memory");
    }
    /// A frame with its own buffers of the given format and size. Throws Error.
    AvFrame(int format, int width, int height) : AvFrame() {
        frame_->format = format;
        frame_->width = width;
        frame_->height = height;
        avCheck(av_frame_get_buffer(frame_, 0), "allocating a video frame");
    }
    ~AvFrame() { av_frame_free(&frame_); }
    AvFrame(AvFrame&& o) noexcept : frame_(std::exchange(o.frame_, nullptr)) {}
    AvFrame& operator=(AvFrame&& o) noexcept {
        std::swap(frame_, o.frame_);
        return *this;
    }
    AvFrame(const AvFrame&) = delete;
    AvFrame& operator=(const AvFrame&) = delete;

    AVFrame* get() const { return frame_; }
    AVFrame* operator->() const { return frame_; }

  private:
    AVFrame* frame_;
};

}  // namespace tfs::video
