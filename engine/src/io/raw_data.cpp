#include "raw_data.h"

#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "tfs/core/error.h"
#include "tfs/core/huge_pages.h"
#include "tfs/core/voxel_layout.h"

namespace tfs::io_detail {

namespace fs = std::filesystem;

namespace {

template <typename T>
T loadSwapped(const unsigned char* p, bool swap) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, p, sizeof(T));
    if (swap) std::reverse(bytes, bytes + sizeof(T));
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
}

template <typename T>
void decodeAs(const unsigned char* src, std::size_t count, bool swap, float* dst) {
    if (!swap) {
        for (std::size_t i = 0; i < count; ++i) {
            T value;
            std::memcpy(&value, src + i * sizeof(T), sizeof(T));
            dst[i] = static_cast<float>(value);
        }
        return;
    }
    for (std::size_t i = 0; i < count; ++i)
        dst[i] = static_cast<float>(loadSwapped<T>(src + i * sizeof(T), true));
}

std::string bytesText(std::uintmax_t n) { return std::to_string(n) + " bytes"; }

std::string gigabytes(double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
    return text;
}

// Voxels decoded per read: large enough to amortise the calls, small enough to stay in cache.
constexpr std::size_t kChunkVoxels = 1 << 18;

}  // namespace

std::string displayName(const fs::path& path) { return path.string(); }

std::string lowerCase(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

std::uintmax_t fileSize(const fs::path& path) {
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (ec || !fs::exists(status)) throw InputError(displayName(path), "file not found");
    if (!fs::is_regular_file(status)) throw InputError(displayName(path), "is not a regular file");
    const auto size = fs::file_size(path, ec);
    if (ec) throw InputError(displayName(path), "cannot read file size: " + ec.message());
    return size;
}

std::size_t expectedBytes(const std::array<int, 3>& dims, ScalarType type,
                          const std::string& file) {
    std::size_t total = byteSize(type);
    for (int d : dims) {
        if (d < 1)
            throw InputError(file, "dimensions must be positive, got " + std::to_string(dims[0]) +
                                       "x" + std::to_string(dims[1]) + "x" +
                                       std::to_string(dims[2]));
        if (total > std::numeric_limits<std::size_t>::max() / static_cast<std::size_t>(d))
            throw InputError(file, "dimensions are too large");
        total *= static_cast<std::size_t>(d);
    }
    // Checked before anything is allocated (the volume's floats and the renderer's gradients): a
    // small (e.g. compressed) file can declare a volume no machine holds, and finding out by
    // allocating takes gigabytes and minutes.
    const double voxels = double(dims[0]) * dims[1] * dims[2];
    const double needed =
        voxels * preparedBytesPerVoxel(resolveLayout(VoxelLayout::automatic, voxels));
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
    if (pages > 0 && pageSize > 0 && needed > double(pages) * double(pageSize))
        throw InputError(file, "a " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
                                   "x" + std::to_string(dims[2]) + " volume needs " +
                                   gigabytes(needed) +
                                   " in memory (its voxels and their gradients), more than this "
                                   "machine's " +
                                   gigabytes(double(pages) * double(pageSize)));
    return total;
}

void readVoxels(const fs::path& path, std::uintmax_t offset, std::size_t count, ScalarType type,
                bool bigEndian, bool exact, std::vector<float>& out) {
    const std::size_t voxel = byteSize(type);
    const std::size_t need = count * voxel;
    const std::uintmax_t size = fileSize(path);
    const std::uintmax_t available = size > offset ? size - offset : 0;
    if (available < need || (exact && available != need)) {
        std::string problem = "holds " + bytesText(available);
        if (offset > 0) problem += " after " + bytesText(offset) + " of header";
        throw InputError(displayName(path),
                         problem + ", dimensions and type need " + bytesText(need));
    }
    resizeForWriting(out, count);
    float* dst = out.data();
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(offset));
    std::vector<unsigned char> chunk(std::min(need, kChunkVoxels * voxel));
    for (std::size_t done = 0; done < count;) {
        const std::size_t n = std::min(count - done, kChunkVoxels);
        in.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(n * voxel));
        if (!in)
            throw InputError(displayName(path), "read failed after " + bytesText(done * voxel));
        decodeVoxels(chunk.data(), n, type, bigEndian, dst + done);
        done += n;
    }
}

void inflateVoxels(const fs::path& path, std::uintmax_t offset, std::size_t skip, std::size_t count,
                   ScalarType type, bool bigEndian, std::vector<float>& out) {
    const std::string file = displayName(path);
    const std::uintmax_t size = fileSize(path);
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(std::min(offset, size)));
    std::uintmax_t unread = size > offset ? size - offset : 0;

    z_stream zs{};
    // 15 + 32: accept both gzip and zlib wrappers.
    if (inflateInit2(&zs, 15 + 32) != Z_OK) throw Error(file + ": zlib initialisation failed");
    struct Guard {
        z_stream* zs;
        ~Guard() { inflateEnd(zs); }
    } guard{&zs};
    const auto corrupt = [&] {
        return InputError(
            file, std::string("corrupt gzip data (") + (zs.msg ? zs.msg : "inflate failed") + ")");
    };

    std::vector<unsigned char> input(1 << 20);
    bool ended = false;
    // Fills out[0, want) from the stream; returns how many bytes it got before the data ran out.
    // nextMember: go on past the end of a gzip member into a concatenated one.
    const auto pull = [&](unsigned char* out, std::size_t want, bool nextMember = true) {
        zs.next_out = out;
        zs.avail_out = static_cast<uInt>(want);
        while (zs.avail_out > 0) {
            if (zs.avail_in == 0 && unread > 0) {
                const auto n =
                    static_cast<std::size_t>(std::min<std::uintmax_t>(unread, input.size()));
                in.read(reinterpret_cast<char*>(input.data()), static_cast<std::streamsize>(n));
                if (!in) throw InputError(file, "read failed");
                unread -= n;
                zs.next_in = input.data();
                zs.avail_in = static_cast<uInt>(n);
            }
            if (ended) {
                // Concatenated gzip members are legal: go on with the next one, if any.
                if (zs.avail_in == 0 || !nextMember) break;
                if (inflateReset(&zs) != Z_OK) throw corrupt();
                ended = false;
            }
            const int ret = inflate(&zs, Z_NO_FLUSH);
            if (ret == Z_STREAM_END) {
                ended = true;
            } else if (ret == Z_BUF_ERROR) {
                if (zs.avail_in == 0 && unread == 0) break;  // input exhausted mid-stream
            } else if (ret != Z_OK) {
                throw corrupt();
            }
        }
        return want - zs.avail_out;
    };

    const std::size_t voxel = byteSize(type);
    const std::size_t need = count * voxel;
    // Deflate cannot expand data more than about 1032:1; checking that first keeps absurd
    // dimensions in a small file from allocating their volume.
    if ((skip + need) / 1100 > unread)
        throw InputError(file, "gzip data of " + bytesText(unread) + " cannot hold the " +
                                   bytesText(skip + need) + " that dimensions and type need");
    resizeForWriting(out, count);
    float* dst = out.data();
    std::vector<unsigned char> chunk(
        std::max<std::size_t>(std::min(need, kChunkVoxels * voxel), 64));
    std::size_t produced = 0;
    const auto shortBy = [&](std::size_t got) {
        return InputError(file, "gzip data ends after " + bytesText(got) +
                                    ", dimensions and type need " + bytesText(skip + need));
    };
    for (std::size_t skipped = 0; skipped < skip;) {
        const std::size_t want = std::min(skip - skipped, chunk.size());
        const std::size_t got = pull(chunk.data(), want);
        skipped += got;
        if (got < want) throw shortBy(skipped);
    }
    for (std::size_t done = 0; done < count;) {
        const std::size_t n = std::min(count - done, kChunkVoxels);
        const std::size_t got = pull(chunk.data(), n * voxel);
        produced += got;
        if (got < n * voxel) throw shortBy(skip + produced);
        decodeVoxels(chunk.data(), n, type, bigEndian, dst + done);
        done += n;
    }
    // More data in this stream means the header's dimensions are too small. (Bytes after the
    // stream's end are tolerated: some writers pad.)
    if (pull(chunk.data(), 64, false) > 0)
        throw InputError(file, "gzip data holds more than the " + bytesText(skip + need) +
                                   " that dimensions and type need");
    // All voxels but no end of stream: the trailer with the checksum is missing, so nothing
    // vouches for the data (a download cut short ends like this).
    if (!ended)
        throw InputError(file, "gzip data is cut short: the stream's end and checksum are missing");
}

void readAsciiVoxels(const fs::path& path, std::uintmax_t offset, std::size_t count,
                     std::vector<float>& out) {
    // A folder opens as a stream on Linux and throws on the first read (found by the fuzzer:
    // "ElementDataFile = ." with ASCII data).
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw InputError(displayName(path), "the voxel data is not a regular file");
    std::string text;
    try {
        std::ifstream in(path, std::ios::binary);
        in.seekg(static_cast<std::streamoff>(offset));
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::ios_base::failure& e) {
        throw InputError(displayName(path), std::string("cannot read the voxel data: ") + e.what());
    }
    out.clear();
    out.reserve(std::min(count, text.size() / 2 + 1));  // dims may be wrong: size by text
    const char* p = text.c_str();
    const char* end = p + text.size();
    while (true) {
        while (p < end && (std::isspace(static_cast<unsigned char>(*p)) || *p == ',')) ++p;
        if (p >= end) break;
        char* next = nullptr;
        const double v = std::strtod(p, &next);
        if (next == p)
            throw InputError(displayName(path), "bad number in ASCII voxel data after " +
                                                    std::to_string(out.size()) + " values");
        if (out.size() == count)
            throw InputError(displayName(path), "ASCII voxel data holds more than the " +
                                                    std::to_string(count) +
                                                    " values the dimensions need");
        out.push_back(static_cast<float>(v));
        p = next;
    }
    if (out.size() < count)
        throw InputError(displayName(path), "ASCII voxel data holds " + std::to_string(out.size()) +
                                                " values, dimensions need " +
                                                std::to_string(count));
}

void decodeVoxels(const unsigned char* src, std::size_t count, ScalarType type, bool bigEndian,
                  float* dst) {
    const bool swap = bigEndian != (std::endian::native == std::endian::big);
    switch (type) {
        case ScalarType::UInt8:
            decodeAs<std::uint8_t>(src, count, false, dst);
            break;
        case ScalarType::Int8:
            decodeAs<std::int8_t>(src, count, false, dst);
            break;
        case ScalarType::UInt16:
            decodeAs<std::uint16_t>(src, count, swap, dst);
            break;
        case ScalarType::Int16:
            decodeAs<std::int16_t>(src, count, swap, dst);
            break;
        case ScalarType::UInt32:
            decodeAs<std::uint32_t>(src, count, swap, dst);
            break;
        case ScalarType::Int32:
            decodeAs<std::int32_t>(src, count, swap, dst);
            break;
        case ScalarType::Float32:
            decodeAs<float>(src, count, swap, dst);
            break;
        case ScalarType::Float64:
            decodeAs<double>(src, count, swap, dst);
            break;
    }
}

}  // namespace tfs::io_detail
