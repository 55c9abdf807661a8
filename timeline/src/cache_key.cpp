#include "tfs/timeline/cache_key.h"

#include <cstdint>
#include <cstdio>

namespace tfs::timeline {

std::string contentHash(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
    return out;
}

std::string volumeKey(const Volume& volume) {
    std::string text;
    auto append = [&text](const void* data, std::size_t bytes) {
        text.append(static_cast<const char*>(data), bytes);
    };
    append(volume.dims.data(), sizeof volume.dims);
    append(volume.spacing.data(), sizeof volume.spacing);
    append(volume.origin.data(), sizeof volume.origin);
    append(volume.data.data(), volume.data.size() * sizeof(float));
    return "volume-" + contentHash(text);
}

}  // namespace tfs::timeline
