#pragma once
// NRRD header parsing (http://teem.sourceforge.net/nrrd/format.html). Done here rather than by
// vtkNrrdReader, which takes a fastest axis of up to 9 samples for vector components and does
// not decode gzip in VTK 9.1.
#include <array>
#include <cstdint>
#include <filesystem>

#include "tfs/core/volume.h"

namespace tfs::io_detail {

enum class NrrdEncoding { Raw, Gzip, Ascii };

struct NrrdHeader {
    std::array<int, 3> dims{1, 1, 1};  ///< spatial axes, padded with 1
    ScalarType type = ScalarType::UInt8;
    bool bigEndian = false;
    NrrdEncoding encoding = NrrdEncoding::Raw;
    std::array<double, 3> spacing{1.0, 1.0, 1.0};
    std::array<double, 3> origin{0.0, 0.0, 0.0};  ///< LPS when orientationKnown
    /// Unit direction of each spatial axis in LPS, from `space directions` in an anatomical
    /// `space` (LPS, RAS, LAS and their 3D-*-handed names); identity otherwise.
    std::array<std::array<double, 3>, 3> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    bool orientationKnown = false;
    std::filesystem::path dataFile;  ///< the header file itself when the data is attached
    std::uintmax_t dataOffset = 0;   ///< where the data starts in dataFile (after the header)
    long long byteSkip = 0;          ///< -1: raw data is the last bytes of the file
    long long lineSkip = 0;
};

/// Parses the header of a .nrrd or .nhdr file. Throws InputError naming `path` for a missing
/// file, a missing NRRD magic, malformed or missing fields, unsupported types or encodings,
/// vector (multi-component) or 4-D data, and multi-file data.
NrrdHeader parseNrrdHeader(const std::filesystem::path& path);

}  // namespace tfs::io_detail
