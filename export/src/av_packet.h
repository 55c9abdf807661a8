#pragma once
// Move-only owner of an AVPacket.
extern "C" {
#include <libavcodec/packet.h>
}

#include <utility>

#include "tfs/core/error.h"

namespace tfs::video {

class AvPacket {
  public:
    AvPacket() : packet_(av_packet_alloc()) {
        if (!packet_) throw Error("allocating a packet: out of memory");
    }
    ~AvPacket() { av_packet_free(&packet_); }
    AvPacket(AvPacket&& o) noexcept : packet_(std::exchange(o.packet_, nullptr)) {}
    AvPacket& operator=(AvPacket&& o) noexcept {
        std::swap(packet_, o.packet_);
        return *this;
    }
    AvPacket(const AvPacket&) = delete;
    AvPacket& operator=(const AvPacket&) = delete;

    AVPacket* get() const { return packet_; }
    AVPacket* operator->() const { return packet_; }

  private:
    AVPacket* packet_;
};

}  // namespace tfs::video
