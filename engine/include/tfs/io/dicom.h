#pragma once
// What a DICOM folder holds, without reading its pixels (GDCM stays private to the io module:
// no GDCM type appears here). Patient identifiers are read only on request (PatientFields) and
// never enter a Volume, so no output made from a volume can carry them.
#include <filesystem>
#include <string>
#include <vector>

namespace tfs {

/// One series of a DICOM folder.
struct DicomSeriesInfo {
    int number = 0;           ///< 1-based, in listDicomSeries' order (what `--series N` counts)
    std::string uid;          ///< SeriesInstanceUID
    std::string description;  ///< SeriesDescription (may be empty)
    std::string modality;     ///< CT, MR, ...
    int slices = 0;           ///< images (frames of multi-frame files included)
    int rows = 0, columns = 0;
};

/// The series of the image files under `folder` (searched to a depth of 8; a DICOMDIR and
/// non-image or non-DICOM files are skipped), ordered by SeriesNumber, then UID.
/// Throws InputError naming the folder when it is missing, holds something that is not a
/// regular file (a pipe would block the reader), or holds no DICOM image.
std::vector<DicomSeriesInfo> listDicomSeries(const std::filesystem::path& folder);

/// The series `selector` names among `series`: a UID, or a 1-based number; empty picks the one
/// with the most slices (the first such). Throws InputError naming `folder` for a selector that
/// matches no series.
const DicomSeriesInfo& selectDicomSeries(const std::vector<DicomSeriesInfo>& series,
                                         const std::string& selector, const std::string& folder);

/// Patient identifiers of a series (protected health information): shown by `info --phi` only.
struct PatientFields {
    std::string name, id, birthDate, accessionNumber;
};
/// Read from the first file of the selected series. Throws InputError as listDicomSeries and
/// selectDicomSeries do.
PatientFields readPatientFields(const std::filesystem::path& folder,
                                const std::string& selector = "");

/// True for a folder, or for a file that starts like DICOM Part 10 (the "DICM" marker after the
/// 128-byte preamble) or is named *.dcm / DICOMDIR. Does not throw.
bool isDicomPath(const std::filesystem::path& path);

}  // namespace tfs
