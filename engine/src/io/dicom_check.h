#pragma once
// A size check on DICOM files that vtkDICOMImageReader lacks: it reads a file whose pixel data
// are cut short without complaint, leaving garbage in the missing part.
#include <cstddef>
#include <filesystem>
#include <string>

namespace tfs::io_detail {

/// Finds the PixelData element of `file` and checks that it holds `expectedBytes` and that the
/// file holds all of it. Throws InputError naming `folder` and the file for short or
/// compressed (encapsulated) pixel data. Files where no PixelData element can be located
/// (big-endian syntaxes) pass unchecked.
void checkDicomPixelData(const std::filesystem::path& file, std::size_t expectedBytes,
                         const std::string& folder);

}  // namespace tfs::io_detail
