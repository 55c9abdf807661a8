#pragma once
// Writing outputs so that a failure never leaves a partial file under the final name.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace tfs {

/// Writes bytes to a temporary file beside `path`, then renames it over `path`.
/// Throws InputError naming `path` when the folder is missing or the write fails.
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

/// Checks before long work that `path` could be written: its folder exists and accepts a file.
/// Throws InputError naming `path` otherwise. Leaves nothing behind.
void checkWritable(const std::filesystem::path& path);

/// Reads a whole file of at most `maxBytes` (the JSON files tfstudio reads, TFs, specs,
/// projects, caches, are kilobytes: a file of gigabytes is a mistake, not to be read into
/// memory). Throws InputError naming `path` when it is missing, unreadable or larger.
std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes = 64u << 20);

}  // namespace tfs
