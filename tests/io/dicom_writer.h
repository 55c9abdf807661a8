#pragma once
// Minimal DICOM CT slices written byte by byte (explicit VR little endian, uncompressed), with
// just the tags a series reader needs: geometry, pixel format, rescale, series identity.
#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace tfs::test {

struct DicomSlice {
    int rows = 0, columns = 0;
    std::vector<std::int32_t> stored;  ///< row-major: row r, column c at r * columns + c
    bool signedPixels = false;
    double slope = 1.0, intercept = 0.0;
    double pixelSpacing = 1.0;  ///< square pixels
    double sliceThickness = 1.0;
    std::array<double, 3> position{0, 0, 0};  ///< ImagePositionPatient
    std::string seriesUid = "1.2.826.0.1.3680043.2.1125.7.1";
    int instance = 1;
};

namespace dicom_detail {

inline void put16(std::vector<unsigned char>& out, unsigned v) {
    out.push_back(static_cast<unsigned char>(v & 0xff));
    out.push_back(static_cast<unsigned char>((v >> 8) & 0xff));
}
inline void put32(std::vector<unsigned char>& out, std::uint32_t v) {
    put16(out, v & 0xffff);
    put16(out, v >> 16);
}

inline void element(std::vector<unsigned char>& out, unsigned group, unsigned elem, const char* vr,
                    std::vector<unsigned char> value) {
    if (value.size() % 2)
        value.push_back(std::string(vr) == "UI" || std::string(vr) == "OB" ? 0 : ' ');
    put16(out, group);
    put16(out, elem);
    out.push_back(static_cast<unsigned char>(vr[0]));
    out.push_back(static_cast<unsigned char>(vr[1]));
    const std::string v(vr);
    if (v == "OB" || v == "OW" || v == "SQ" || v == "UN" || v == "UT") {
        put16(out, 0);
        put32(out, static_cast<std::uint32_t>(value.size()));
    } else {
        put16(out, static_cast<unsigned>(value.size()));
    }
    out.insert(out.end(), value.begin(), value.end());
}

inline void text(std::vector<unsigned char>& out, unsigned group, unsigned elem, const char* vr,
                 const std::string& s) {
    element(out, group, elem, vr, std::vector<unsigned char>(s.begin(), s.end()));
}
inline void ushort(std::vector<unsigned char>& out, unsigned group, unsigned elem, unsigned v) {
    std::vector<unsigned char> b;
    put16(b, v);
    element(out, group, elem, "US", b);
}
inline std::string ds(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace dicom_detail

/// The bytes of one DICOM Part 10 file holding `slice`.
inline std::vector<unsigned char> dicomFile(const DicomSlice& s) {
    using namespace dicom_detail;
    const std::string sop = "1.2.826.0.1.3680043.2.1125.8." + std::to_string(s.instance);
    std::vector<unsigned char> meta;
    element(meta, 0x0002, 0x0001, "OB", {0, 1});
    text(meta, 0x0002, 0x0002, "UI", "1.2.840.10008.5.1.4.1.1.2");
    text(meta, 0x0002, 0x0003, "UI", sop);
    text(meta, 0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1");
    text(meta, 0x0002, 0x0012, "UI", "1.2.826.0.1.3680043.2.1125.9");

    std::vector<unsigned char> out;
    for (int i = 0; i < 128; ++i) out.push_back(0);  // preamble
    for (char c : std::string("DICM")) out.push_back(static_cast<unsigned char>(c));
    std::vector<unsigned char> length;
    put32(length, static_cast<std::uint32_t>(meta.size()));
    element(out, 0x0002, 0x0000, "UL", length);
    out.insert(out.end(), meta.begin(), meta.end());

    const auto& p = s.position;
    text(out, 0x0008, 0x0016, "UI", "1.2.840.10008.5.1.4.1.1.2");
    text(out, 0x0008, 0x0018, "UI", sop);
    text(out, 0x0008, 0x0060, "CS", "CT");
    text(out, 0x0010, 0x0010, "PN", "Phantom^Test");
    text(out, 0x0018, 0x0050, "DS", ds(s.sliceThickness));
    text(out, 0x0020, 0x000D, "UI", "1.2.826.0.1.3680043.2.1125.6");
    text(out, 0x0020, 0x000E, "UI", s.seriesUid);
    text(out, 0x0020, 0x0013, "IS", std::to_string(s.instance));
    text(out, 0x0020, 0x0032, "DS", ds(p[0]) + "\\" + ds(p[1]) + "\\" + ds(p[2]));
    text(out, 0x0020, 0x0037, "DS", "1\\0\\0\\0\\1\\0");
    text(out, 0x0020, 0x1041, "DS", ds(p[2]));
    ushort(out, 0x0028, 0x0002, 1);
    text(out, 0x0028, 0x0004, "CS", "MONOCHROME2");
    ushort(out, 0x0028, 0x0010, static_cast<unsigned>(s.rows));
    ushort(out, 0x0028, 0x0011, static_cast<unsigned>(s.columns));
    text(out, 0x0028, 0x0030, "DS", ds(s.pixelSpacing) + "\\" + ds(s.pixelSpacing));
    ushort(out, 0x0028, 0x0100, 16);
    ushort(out, 0x0028, 0x0101, 16);
    ushort(out, 0x0028, 0x0102, 15);
    ushort(out, 0x0028, 0x0103, s.signedPixels ? 1 : 0);
    text(out, 0x0028, 0x1052, "DS", ds(s.intercept));
    text(out, 0x0028, 0x1053, "DS", ds(s.slope));
    std::vector<unsigned char> pixels;
    for (std::int32_t v : s.stored) put16(pixels, static_cast<unsigned>(v) & 0xffff);
    element(out, 0x7FE0, 0x0010, "OW", pixels);
    return out;
}

}  // namespace tfs::test
