#include "dicom_check.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

#include "tfs/core/error.h"

namespace tfs::io_detail {

namespace {

std::uint32_t le32(const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

}  // namespace

void checkDicomPixelData(const std::filesystem::path& file, std::size_t expectedBytes,
                         const std::string& folder) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                           std::istreambuf_iterator<char>());
    const std::string name = file.filename().string();
    // Tag (7FE0,0010) in little endian. A match counts only if what follows is a plausible
    // element header: explicit VR "OW"/"OB" or an implicit length equal to the expected size,
    // so pixel values that happen to contain these bytes are not taken for the tag.
    static constexpr std::array<unsigned char, 4> kTag = {0xE0, 0x7F, 0x10, 0x00};
    auto it = bytes.begin();
    while ((it = std::search(it, bytes.end(), kTag.begin(), kTag.end())) != bytes.end()) {
        const std::size_t pos = static_cast<std::size_t>(it - bytes.begin());
        ++it;
        if (pos + 12 > bytes.size()) break;
        const unsigned char* p = bytes.data() + pos;
        std::size_t start = 0;
        std::uint32_t length = 0;
        if ((p[4] == 'O' && (p[5] == 'W' || p[5] == 'B')) && p[6] == 0 && p[7] == 0) {
            start = pos + 12;
            length = le32(p + 8);
        } else if (le32(p + 4) == expectedBytes) {
            start = pos + 8;
            length = le32(p + 4);
        } else {
            continue;
        }
        if (length == 0xFFFFFFFFu)
            throw InputError(folder, name +
                                         ": DICOM pixel data of undefined length (encapsulated) "
                                         "under an uncompressed transfer syntax");
        if (length < expectedBytes)
            throw InputError(folder, name + ": DICOM pixel data holds " + std::to_string(length) +
                                         " bytes, rows x columns need " +
                                         std::to_string(expectedBytes));
        if (start + expectedBytes > bytes.size())
            throw InputError(
                folder, name + ": DICOM file is truncated (pixel data holds " +
                            std::to_string(bytes.size() - std::min(start, bytes.size())) + " of " +
                            std::to_string(expectedBytes) + " bytes)");
        return;
    }
}

void checkEncapsulatedPixelData(const std::filesystem::path& file, const std::string& folder) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                           std::istreambuf_iterator<char>());
    const std::string name = file.filename().string();
    // (7FE0,0010) OB, undefined length, then items (FFFE,E000) and the delimiter (FFFE,E0DD).
    static constexpr std::array<unsigned char, 12> kHeader = {0xE0, 0x7F, 0x10, 0x00, 'O',  'B',
                                                              0,    0,    0xFF, 0xFF, 0xFF, 0xFF};
    const auto it = std::search(bytes.begin(), bytes.end(), kHeader.begin(), kHeader.end());
    if (it == bytes.end()) return;
    std::size_t pos = static_cast<std::size_t>(it - bytes.begin()) + kHeader.size();
    while (pos + 8 <= bytes.size()) {
        const unsigned char* p = bytes.data() + pos;
        const bool item = p[0] == 0xFE && p[1] == 0xFF && p[2] == 0x00 && p[3] == 0xE0;
        const bool end = p[0] == 0xFE && p[1] == 0xFF && p[2] == 0xDD && p[3] == 0xE0;
        if (end) return;
        if (!item)
            throw InputError(folder, name +
                                         ": DICOM compressed pixel data is corrupt (no item "
                                         "where a fragment should start)");
        pos += 8 + static_cast<std::size_t>(le32(p + 4));
    }
    throw InputError(folder, name +
                                 ": DICOM file is truncated (its compressed pixel data ends "
                                 "before the last fragment)");
}

}  // namespace tfs::io_detail
