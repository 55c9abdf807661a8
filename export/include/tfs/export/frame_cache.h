#pragma once
// Rendered frames kept on disk by content hash, so a re-export renders only what changed and a
// killed export resumes where it stopped.
#include <filesystem>
#include <optional>
#include <string>

#include "tfs/core/camera.h"
#include "tfs/core/image.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/transfer_function.h"

namespace tfs::video {

/// Hex hash of what decides a frame's pixels: the volume's key, the TF (as JSON), the camera and
/// the render settings that matter (size, sampling, opacity unit, background, shading, bins).
std::string frameKey(const std::string& volumeKey, const TransferFunction& tf, const Camera& camera,
                     const RenderSettings& settings);

/// PNG files `frame-<key>.png` in one folder. An empty folder disables the cache.
class FrameCache {
  public:
    FrameCache() = default;
    explicit FrameCache(std::filesystem::path folder);

    [[nodiscard]] bool enabled() const { return !folder_.empty(); }
    [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
    /// The cached frame, or nothing when missing, unreadable or of another size (then it is
    /// rendered again and overwritten). Throws nothing.
    [[nodiscard]] std::optional<Image> load(const std::string& key, int width, int height) const;
    /// Whether a file for `key` is there (not whether it loads). Throws nothing.
    [[nodiscard]] bool contains(const std::string& key) const;
    /// Writes atomically (concurrent stores of one key are safe). Throws InputError when the
    /// folder cannot be created or written.
    void store(const std::string& key, const Image& image) const;

  private:
    [[nodiscard]] std::filesystem::path file(const std::string& key) const;
    std::filesystem::path folder_;
};

}  // namespace tfs::video
