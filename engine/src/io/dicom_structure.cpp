#include "dicom_structure.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>

namespace tfs::io_detail {
namespace {

constexpr std::uint32_t kUndefined = 0xffffffffu;
constexpr int kMaxDepth = 64;

std::string tagText(std::uint16_t group, std::uint16_t element) {
    char s[16];
    std::snprintf(s, sizeof s, "(%04X,%04X)", group, element);
    return s;
}

class Walker {
  public:
    Walker(std::ifstream& in, std::uint64_t size) : in_(in), size_(size) {}

    /// Elements from `pos` on in the given encoding until the pixel data (top level), `end`,
    /// an item delimiter (nested) or something not worth judging (left to GDCM).
    std::string walk(std::uint64_t pos, std::uint64_t end, bool explicitVr, bool bigEndian,
                     int depth) {
        if (depth > kMaxDepth) return giveUp();  // a stack of nested sequences: GDCM judges
        while (pos < end) {
            if (pos + 8 > size_) return "it ends inside an element header at byte " + at(pos);
            unsigned char h[12];
            if (!read(pos, h, 8)) return "it cannot be read";
            const std::uint16_t group = u16(h, bigEndian), element = u16(h + 2, bigEndian);
            if (group == 0xfffe) {  // items and delimiters: 4-byte length, no VR
                const std::uint32_t length = u32(h + 4, bigEndian);
                if (element == 0xe00d || element == 0xe0dd) {
                    pos_ = pos + 8;
                    return {};
                }
                if (element != 0xe000 || depth == 0) return giveUp();
                if (length == kUndefined) {
                    if (auto p = walk(pos + 8, size_, explicitVr, bigEndian, depth + 1);
                        !p.empty() || stopped_)
                        return p;
                    pos = pos_;
                } else {
                    if (pos + 8 + length > size_) return ends(group, element, pos + 8 + length);
                    pos += 8 + length;
                }
                continue;
            }
            if (depth == 0 && group == 0x7fe0 && element == 0x0010) return {};
            std::uint64_t header = 8;
            std::uint32_t length = 0;
            if (explicitVr) {
                const char a = static_cast<char>(h[4]), b = static_cast<char>(h[5]);
                if (a < 'A' || a > 'Z' || b < 'A' || b > 'Z') return giveUp();
                const std::string vr{a, b};
                if (vr == "OB" || vr == "OD" || vr == "OF" || vr == "OL" || vr == "OV" ||
                    vr == "OW" || vr == "SQ" || vr == "SV" || vr == "UC" || vr == "UN" ||
                    vr == "UR" || vr == "UT" || vr == "UV") {
                    if (pos + 12 > size_)
                        return "it ends inside the header of element " + tagText(group, element);
                    if (!read(pos, h, 12)) return "it cannot be read";
                    header = 12;
                    length = u32(h + 8, bigEndian);
                } else {
                    length = u16(h + 6, bigEndian);
                }
            } else {
                length = u32(h + 4, bigEndian);
            }
            if (length == kUndefined) {  // a sequence (or UN) of items up to its delimiter
                if (auto p = walk(pos + header, size_, explicitVr, bigEndian, depth + 1);
                    !p.empty() || stopped_)
                    return p;
                pos = pos_;
                continue;
            }
            if (pos + header + length > size_) return ends(group, element, pos + header + length);
            pos += header + length;
        }
        if (depth > 0) return "it ends inside a sequence that is never closed";
        return {};
    }

  private:
    // Something this walk does not model (odd VRs, stray items): GDCM's own heuristics judge.
    std::string giveUp() {
        stopped_ = true;
        return {};
    }
    bool read(std::uint64_t pos, unsigned char* out, std::streamsize n) {
        in_.clear();
        in_.seekg(static_cast<std::streamoff>(pos));
        in_.read(reinterpret_cast<char*>(out), n);
        return in_.gcount() == n;
    }
    static std::uint16_t u16(const unsigned char* p, bool big) {
        return static_cast<std::uint16_t>(big ? p[0] << 8 | p[1] : p[1] << 8 | p[0]);
    }
    static std::uint32_t u32(const unsigned char* p, bool big) {
        return big ? std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | p[2] << 8 | p[3]
                   : std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 | p[1] << 8 | p[0];
    }
    std::string at(std::uint64_t pos) const {
        return std::to_string(pos) + " of " + std::to_string(size_);
    }
    std::string ends(std::uint16_t group, std::uint16_t element, std::uint64_t needed) const {
        return "it ends inside element " + tagText(group, element) + " (which needs " +
               std::to_string(needed) + " bytes, the file has " + std::to_string(size_) + ")";
    }

    std::ifstream& in_;
    std::uint64_t size_;
    std::uint64_t pos_ = 0;  ///< where a nested walk stopped
    bool stopped_ = false;
};

}  // namespace

std::string dicomStructureProblem(const std::filesystem::path& path) {
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) return {};
    std::ifstream in(path, std::ios::binary);
    char marker[4] = {};
    in.seekg(128);
    in.read(marker, 4);
    if (in.gcount() != 4 || std::string(marker, 4) != "DICM") return {};
    // The meta header: explicit VR little endian group 0002, its transfer syntax inside.
    Walker walker(in, size);
    std::uint64_t pos = 132;
    std::string syntax;
    while (true) {
        if (pos == size) return "it ends after its meta header, before any data set";
        if (pos + 8 > size) return "it ends inside its meta header";
        unsigned char h[12];
        in.clear();
        in.seekg(static_cast<std::streamoff>(pos));
        in.read(reinterpret_cast<char*>(h), 8);
        if (in.gcount() != 8) return "it cannot be read";
        if (h[0] != 0x02 || h[1] != 0x00) break;
        const std::string vr{static_cast<char>(h[4]), static_cast<char>(h[5])};
        std::uint64_t header = 8, length = h[6] | h[7] << 8;
        if (vr == "OB" || vr == "OW" || vr == "UN" || vr == "SQ" || vr == "UT") {
            if (pos + 12 > size) return "it ends inside its meta header";
            in.read(reinterpret_cast<char*>(h + 8), 4);
            header = 12;
            length = h[8] | h[9] << 8 | h[10] << 16 | std::uint64_t(h[11]) << 24;
        }
        if (pos + header + length > size) return "it ends inside its meta header";
        if ((h[2] | h[3] << 8) == 0x0010) {
            syntax.resize(length);
            in.read(syntax.data(), static_cast<std::streamsize>(length));
            while (!syntax.empty() && (syntax.back() == '\0' || syntax.back() == ' '))
                syntax.pop_back();
        }
        pos += header + length;
    }
    if (syntax == "1.2.840.10008.1.2.1.99") return {};  // deflated: GDCM inflates it
    const bool implicitVr = syntax == "1.2.840.10008.1.2";
    const bool bigEndian = syntax == "1.2.840.10008.1.2.2";
    return walker.walk(pos, size, !implicitVr, bigEndian, 0);
}

}  // namespace tfs::io_detail
