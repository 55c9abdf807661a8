#pragma once
// Scanning a DICOM folder with GDCM: every file's header up to the pixel data, grouped by
// series. Private to the io module.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "tfs/io/dicom.h"

namespace tfs::io_detail {

/// The header fields of one image file that the series reader needs.
struct DicomFile {
    std::filesystem::path path;
    std::string seriesUid, description, modality, transferSyntax;
    int seriesNumber = 0, instance = 0;
    int rows = 0, columns = 0, frames = 1, bitsAllocated = 0;
    bool hasPosition = false, hasOrientation = false;
    std::array<double, 3> position{0, 0, 0};              ///< ImagePositionPatient
    std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};  ///< ImageOrientationPatient
    bool knownSyntax = true;                              ///< GDCM knows the transfer syntax
};

struct DicomSeriesFiles {
    DicomSeriesInfo info;
    std::vector<DicomFile> files;
};

/// The folder's series, in listDicomSeries' order. `path` may also be one DICOM file or a
/// DICOMDIR: its folder is scanned (and, for a file, its own series is the one `series`
/// names when the caller passes that file's UID). Throws InputError as listDicomSeries.
std::vector<DicomSeriesFiles> scanDicomFolder(const std::filesystem::path& folder,
                                              const std::string& file);

enum class HeaderResult { Image, NotAnImage, Unreadable };
/// The header of one file: Image (filled in), NotAnImage (DICOM without pixels: DICOMDIR,
/// reports) or Unreadable (not DICOM, or GDCM cannot parse it). Does not throw.
HeaderResult readDicomHeader(const std::filesystem::path& path, DicomFile& out);

/// The TransferSyntaxUID of a Part 10 file's meta header (empty when there is none). Does not
/// throw.
std::string metaTransferSyntax(const std::filesystem::path& path);
/// The value of meta header element (0002,`element`) as text, trailing padding removed (empty
/// when absent or not Part 10). Does not throw.
std::string metaElement(const std::filesystem::path& path, unsigned element);

/// Turns GDCM's console messages off (process-wide, once). Does not throw.
void silenceGdcm();

}  // namespace tfs::io_detail
