#pragma once
// Shared by the fuzz harnesses: inputs the readers take by path go through a file in /dev/shm
// (one per process, so parallel fuzzing jobs do not collide), and every tfs::Error is an
// expected outcome; anything else (a crash, a sanitizer report, another exception) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace tfs::fuzz {

inline std::filesystem::path scratchFile(const std::string& extension) {
    const std::filesystem::path dir =
        std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    return dir / ("tfs-fuzz-" + std::to_string(::getpid()) + extension);
}

inline void writeFile(const std::filesystem::path& path, const std::uint8_t* data,
                      std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace tfs::fuzz
