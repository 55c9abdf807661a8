#pragma once
// Test hooks of the encoder, for tests only (not installed).
#include <cstdint>
#include <filesystem>
#include <memory>

#include "tfs/export/video_encoder.h"

namespace tfs::video {

struct EncoderTesting {
    /// An encoder whose file writes fail with ENOSPC once `bytes` have been written: a full disk.
    static std::unique_ptr<VideoEncoder> withFailingWriter(const std::filesystem::path& path,
                                                           const EncoderSettings& settings,
                                                           std::int64_t bytes) {
        return std::unique_ptr<VideoEncoder>(new VideoEncoder(path, settings, bytes));
    }
};

}  // namespace tfs::video
