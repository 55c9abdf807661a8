#pragma once
// The per-format readers behind loadVolume. Each returns a Volume with dims, spacing, origin,
// sourceType, source and data set, and throws InputError naming the file on bad input; loadVolume
// validates the result.
#include <filesystem>
#include <string>

#include "tfs/core/volume.h"
#include "tfs/io/volume_io.h"

namespace tfs::io_detail {

Volume readRaw(const std::filesystem::path& path, const RawLayout& layout);
Volume readNrrd(const std::filesystem::path& path);
Volume readMetaImage(const std::filesystem::path& path);
Volume readNifti(const std::filesystem::path& path);
Volume readVtkXmlImage(const std::filesystem::path& path);
/// `path` is a folder, a DICOM file (its series is read) or a DICOMDIR (its folder is read);
/// `series` a UID or 1-based number (see selectDicomSeries), empty for the largest series.
Volume readDicomSeries(const std::filesystem::path& path, const std::string& series);

}  // namespace tfs::io_detail
