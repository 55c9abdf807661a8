#pragma once
// Byte-level helpers shared by the readers that parse their own headers (NRRD, MetaImage, raw):
// size checks before reading, decoding packed voxels of any type and byte order, gzip inflation.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tfs/core/volume.h"

namespace tfs::io_detail {

/// The path as it appears in messages.
std::string displayName(const std::filesystem::path& path);

/// Lower-cased copy (ASCII).
std::string lowerCase(std::string text);

/// Size of a regular file. Throws InputError naming `path` when it is missing or not a file.
std::uintmax_t fileSize(const std::filesystem::path& path);

/// Bytes that dims x type need. Throws InputError naming `file` on non-positive dims, overflow,
/// or a volume whose voxels and gradients would not fit this machine's physical memory.
std::size_t expectedBytes(const std::array<int, 3>& dims, ScalarType type, const std::string& file);

/// Reads `count` voxels of `type` from `offset` into `out` (resized once the file size is
/// checked), chunk by chunk with no file-sized staging buffer. Throws InputError naming `path`
/// when the file holds fewer bytes, or more when `exact` (dims that do not match the file size).
void readVoxels(const std::filesystem::path& path, std::uintmax_t offset, std::size_t count,
                ScalarType type, bool bigEndian, bool exact, std::vector<float>& out);

/// Inflates the gzip (or zlib) stream that starts at `offset`, drops its first `skip` bytes and
/// decodes the next `count` voxels into `out` (resized to count). Throws InputError naming `path`
/// when the stream is corrupt, shorter or longer.
void inflateVoxels(const std::filesystem::path& path, std::uintmax_t offset, std::size_t skip,
                   std::size_t count, ScalarType type, bool bigEndian, std::vector<float>& out);

/// Parses `count` whitespace- or comma-separated numbers from `offset` to the end of the file.
/// Throws InputError naming `path` for a bad number, fewer values or more.
void readAsciiVoxels(const std::filesystem::path& path, std::uintmax_t offset, std::size_t count,
                     std::vector<float>& out);

/// Converts `count` packed voxels of `type` stored in the given byte order to float.
void decodeVoxels(const unsigned char* src, std::size_t count, ScalarType type, bool bigEndian,
                  float* dst);

}  // namespace tfs::io_detail
