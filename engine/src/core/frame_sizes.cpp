#include "tfs/core/frame_sizes.h"

#include <algorithm>
#include <cctype>

namespace tfs {

const std::vector<FrameSize>& frameSizes() {
    static const std::vector<FrameSize> sizes{
        {"1080p", 1920, 1080, "Full HD 16:9 (1920 x 1080)"},
        {"720p", 1280, 720, "HD 16:9 (1280 x 720)"},
        {"square-1080", 1080, 1080, "Square 1080 x 1080, for social media"},
        {"4k", 3840, 2160, "4K UHD 16:9 (3840 x 2160)"},
    };
    return sizes;
}

std::optional<FrameSize> findFrameSize(const std::string& name) {
    std::string n = name;
    std::transform(n.begin(), n.end(), n.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const FrameSize& s : frameSizes())
        if (s.name == n) return s;
    return std::nullopt;
}

std::string frameSizeNames() {
    std::string names;
    for (const FrameSize& s : frameSizes()) names += (names.empty() ? "" : ", ") + s.name;
    return names;
}

}  // namespace tfs
