#pragma once
// Named image sizes for videos and stills, shared by the CLI (`--size 1080p`) and the studio's
// export dialog so both offer the same. Any width x height frames the volume alike: the
// renderer fits the volume's bounding sphere to the image height and a wider image shows more
// background at the sides, never a stretched volume.
#include <optional>
#include <string>
#include <vector>

namespace tfs {

struct FrameSize {
    std::string name;  ///< "1080p", ... (what --size takes)
    int width = 0, height = 0;
    std::string description;  ///< one line, for menus and --help
};

/// 1080p, 720p, square-1080 and 4k, in that order. Does not throw.
const std::vector<FrameSize>& frameSizes();

/// The named size (case-insensitive), or nothing.
std::optional<FrameSize> findFrameSize(const std::string& name);

/// "1080p, 720p, square-1080, 4k", for messages.
std::string frameSizeNames();

}  // namespace tfs
