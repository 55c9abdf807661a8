#pragma once
// Writing outputs so that a failure never leaves a partial file under the final name.
#include <filesystem>
#include <string_view>

namespace tfs {

/// Writes bytes to a temporary file beside `path`, then renames it over `path`.
/// Throws InputError naming `path` when the folder is missing or the write fails.
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

/// Checks before long work that `path` could be written: its folder exists and accepts a file.
/// Throws InputError naming `path` otherwise. Leaves nothing behind.
void checkWritable(const std::filesystem::path& path);

/// Reads a whole file. Throws InputError naming `path` when it is missing or unreadable.
std::string readFile(const std::filesystem::path& path);

}  // namespace tfs
