#pragma once
// Writers for the io tests: synthetic volumes with known voxel values, encoded by hand in the
// byte layouts the readers must decode.
#include <zlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tfs/core/volume.h"

namespace tfs::test {

/// A distinct value per voxel: i + 7j + 53k + offset (exact in every type for small dims).
inline float rampValue(int i, int j, int k, float offset = 0.0f) {
    return static_cast<float>(i + 7 * j + 53 * k) + offset;
}

inline std::vector<float> ramp(const std::array<int, 3>& dims, float offset = 0.0f) {
    std::vector<float> v;
    for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j)
            for (int i = 0; i < dims[0]; ++i) v.push_back(rampValue(i, j, k, offset));
    return v;
}

template <typename T>
void appendValue(std::vector<unsigned char>& out, T value, bool bigEndian) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if (bigEndian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
    out.insert(out.end(), b, b + sizeof(T));
}

/// Packs values as `type` in the given byte order.
inline std::vector<unsigned char> encode(const std::vector<float>& values, ScalarType type,
                                         bool bigEndian = false) {
    std::vector<unsigned char> out;
    for (float v : values) {
        switch (type) {
            case ScalarType::UInt8:
                appendValue(out, static_cast<std::uint8_t>(v), bigEndian);
                break;
            case ScalarType::Int8:
                appendValue(out, static_cast<std::int8_t>(v), bigEndian);
                break;
            case ScalarType::UInt16:
                appendValue(out, static_cast<std::uint16_t>(v), bigEndian);
                break;
            case ScalarType::Int16:
                appendValue(out, static_cast<std::int16_t>(v), bigEndian);
                break;
            case ScalarType::UInt32:
                appendValue(out, static_cast<std::uint32_t>(v), bigEndian);
                break;
            case ScalarType::Int32:
                appendValue(out, static_cast<std::int32_t>(v), bigEndian);
                break;
            case ScalarType::Float32:
                appendValue(out, v, bigEndian);
                break;
            case ScalarType::Float64:
                appendValue(out, static_cast<double>(v), bigEndian);
                break;
        }
    }
    return out;
}

/// gzip-wrapped deflate of `bytes`.
inline std::vector<unsigned char> gzip(const std::vector<unsigned char>& bytes) {
    z_stream zs{};
    if (deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw std::runtime_error("deflateInit2 failed");
    std::vector<unsigned char> out(deflateBound(&zs, bytes.size()) + 32);
    zs.next_in = const_cast<unsigned char*>(bytes.data());
    zs.avail_in = static_cast<uInt>(bytes.size());
    zs.next_out = out.data();
    zs.avail_out = static_cast<uInt>(out.size());
    const int ret = deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    if (ret != Z_STREAM_END) throw std::runtime_error("deflate failed");
    return out;
}

inline void writeFile(const std::filesystem::path& path, const std::string& text,
                      const std::vector<unsigned char>& bytes = {}) {
    std::ofstream out(path, std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

/// First 16 bytes of a PNG file: what a PNG renamed to a volume extension starts with.
inline std::vector<unsigned char> pngSignature() {
    return {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
}

/// Expects every voxel of `v` to equal f(i, j, k) exactly.
inline int countMismatches(const Volume& v, const std::function<float(int, int, int)>& f) {
    int bad = 0;
    for (int k = 0; k < v.dims[2]; ++k)
        for (int j = 0; j < v.dims[1]; ++j)
            for (int i = 0; i < v.dims[0]; ++i)
                if (v.at(i, j, k) != f(i, j, k)) ++bad;
    return bad;
}

}  // namespace tfs::test

#include <gtest/gtest.h>

#include <optional>

#include "tfs/core/error.h"
#include "tfs/io/volume_io.h"

namespace tfs::test {

/// Expects loadVolume(path) to throw InputError naming the file and containing `fragment`.
inline void expectInputError(const std::filesystem::path& path, const std::string& fragment,
                             const std::optional<RawLayout>& raw = {}) {
    try {
        (void)loadVolume(path, raw);
        ADD_FAILURE() << "no InputError for " << path;
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.filename().string()), std::string::npos) << what;
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    }
}

/// "NRRD0004\n" then one line per field (no blank line: callers add it for attached data).
inline std::string nrrdHeader(std::initializer_list<std::string> fields) {
    std::string text = "NRRD0004\n# written by the tfs io tests\n";
    for (const auto& f : fields) text += f + "\n";
    return text;
}

}  // namespace tfs::test
