#pragma once
// A size check on uncompressed DICOM files, done before GDCM decodes them: it names how much of
// the pixel data a truncated file holds.
#include <cstddef>
#include <filesystem>
#include <string>

namespace tfs::io_detail {

/// Finds the PixelData element of `file` and checks that it holds `expectedBytes` and that the
/// file holds all of it. Throws InputError naming `folder` and the file for short or
/// pixel data of undefined length (encapsulated) in a file of an uncompressed transfer syntax.
/// Files where no PixelData element can be located (big-endian syntaxes) pass unchecked.
void checkDicomPixelData(const std::filesystem::path& file, std::size_t expectedBytes,
                         const std::string& folder);

/// For a compressed (encapsulated) transfer syntax: walks the PixelData fragments of `file` and
/// checks that all of them and the closing delimiter lie within the file (a JPEG decoder fed a
/// cut-off stream may return a partial image without complaint). Throws InputError naming
/// `folder` and the file when they do not. Files where no encapsulated PixelData element can be
/// located pass unchecked.
void checkEncapsulatedPixelData(const std::filesystem::path& file, const std::string& folder);

}  // namespace tfs::io_detail
