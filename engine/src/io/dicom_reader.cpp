#include <DICOMAppHelper.h>
#include <vtkDICOMImageReader.h>
#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "dicom_check.h"
#include "raw_data.h"
#include "readers.h"
#include "tfs/core/error.h"
#include "vtk_support.h"

namespace tfs::io_detail {

namespace {

// Exposes the parse results that vtkDICOMImageReader keeps to itself: the series found and the
// slices' positions along the slice normal, in the order VTK stacks them.
class SeriesReader : public vtkDICOMImageReader {
  public:
    static SeriesReader* New();
    vtkTypeMacro(SeriesReader, vtkDICOMImageReader)

        std::size_t seriesCount() {
        std::vector<std::string> uids;
        AppHelper->GetSeriesUIDs(uids);
        return uids.size();
    }
    std::vector<std::pair<float, std::string>> stackedSlices() {
        std::vector<std::pair<float, std::string>> slices;
        AppHelper->GetImagePositionPatientFilenamePairs(slices, false);  // as VTK orders them
        return slices;
    }
};
vtkStandardNewMacro(SeriesReader);

std::array<double, 3> sliceNormal(const float* orientation) {
    const double r[3] = {orientation[0], orientation[1], orientation[2]};
    const double c[3] = {orientation[3], orientation[4], orientation[5]};
    std::array<double, 3> n = {r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2],
                               r[0] * c[1] - r[1] * c[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len < 1e-6) return {0.0, 0.0, 1.0};  // no ImageOrientationPatient: assume axial
    for (double& v : n) v /= len;
    return n;
}

std::string baseName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

std::string millimetres(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g mm", v);
    return text;
}

}  // namespace

Volume readDicomSeries(const std::filesystem::path& folder) {
    const std::string file = displayName(folder);
    // VTK opens every entry of the folder: a FIFO (or a device) would block it for ever.
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        const auto status = entry.symlink_status(ec);
        if (ec) break;
        if (!std::filesystem::is_regular_file(status) && !std::filesystem::is_directory(status) &&
            !std::filesystem::is_symlink(status))
            throw InputError(file, "folder holds " + entry.path().filename().string() +
                                       ", which is not a regular file (a pipe or device); a "
                                       "DICOM folder must hold files only");
        if (std::filesystem::is_symlink(status) &&
            !std::filesystem::is_regular_file(entry.status(ec)) &&
            !std::filesystem::is_directory(entry.status(ec)))
            throw InputError(file, "folder holds " + entry.path().filename().string() +
                                       ", a link to something that is not a regular file");
    }
    auto reader = vtkSmartPointer<SeriesReader>::New();
    reader->SetDirectoryName(file.c_str());
    std::vector<std::pair<float, std::string>> slices;
    {
        VtkMessageCapture capture;  // VTK complains about every non-DICOM file it meets
        reader->UpdateInformation();
        slices = reader->stackedSlices();
    }
    if (slices.empty()) throw InputError(file, "folder holds no readable DICOM image files");
    if (const std::size_t n = reader->seriesCount(); n > 1)
        throw InputError(file, "folder holds " + std::to_string(n) +
                                   " DICOM series; give a folder with one series");
    if (reader->GetNumberOfComponents() != 1)
        throw InputError(file, "holds " + std::to_string(reader->GetNumberOfComponents()) +
                                   "-component (colour) DICOM images; only scalar volumes are "
                                   "supported");
    const int bits = reader->GetBitsAllocated();
    if (bits != 8 && bits != 16)
        throw InputError(file, "DICOM images with " + std::to_string(bits) +
                                   " bits allocated are not supported (8 or 16 are read)");

    // VTK takes the slice spacing from the first two slices only; a missing slice or a
    // duplicate would silently distort the volume, so check them all.
    const bool descending = slices.size() > 1 && slices.front().first > slices.back().first;
    auto ascending = slices;
    if (descending) std::reverse(ascending.begin(), ascending.end());
    double spacingZ = 0.0;
    for (std::size_t i = 1; i < ascending.size(); ++i) {
        const double step = ascending[i].first - ascending[i - 1].first;
        if (step < 1e-4)
            throw InputError(file, "two DICOM slices lie at the same position (" +
                                       baseName(ascending[i - 1].second) + ", " +
                                       baseName(ascending[i].second) + ")");
        if (i == 1) spacingZ = step;
        if (std::abs(step - spacingZ) > 0.01 * spacingZ + 1e-3)
            throw InputError(file, "DICOM slices are unevenly spaced: " + millimetres(step) +
                                       " before " + baseName(ascending[i].second) + ", " +
                                       millimetres(spacingZ) +
                                       " between the first two "
                                       "(a missing slice?)");
    }

    const std::size_t sliceBytes =
        static_cast<std::size_t>(reader->GetWidth()) * reader->GetHeight() * (bits / 8);
    for (const auto& slice : slices) checkDicomPixelData(slice.second, sliceBytes, file);

    updateReader(reader, file, "cannot read DICOM series");
    vtkImageData* image = reader->GetOutput();
    // VTK stacks rows bottom-up and slices by descending position; store DICOM's own row order
    // and slices by ascending position along the normal instead, so that voxel (i, j, k) is
    // column i, row j of the k-th slice and the origin is that slice's ImagePositionPatient.
    Volume volume = toVolume(image, image->GetPointData()->GetScalars(), file, true, descending);
    volume.sourceType = bits == 8                               ? ScalarType::UInt8
                        : reader->GetPixelRepresentation() == 1 ? ScalarType::Int16
                                                                : ScalarType::UInt16;
    if (slices.size() > 1) volume.spacing[2] = spacingZ;

    // VTK has applied RescaleSlope/Intercept already. With a non-integer slope it reads signed
    // 16-bit pixels as unsigned, which puts negative raw values 65536 * slope too high.
    const double slope = reader->GetRescaleSlope();
    const double intercept = reader->GetRescaleOffset();
    if (image->GetScalarType() == VTK_FLOAT && bits == 16 &&
        reader->GetPixelRepresentation() == 1 && slope != 0.0) {
        for (float& v : volume.data) {
            const double stored = std::round((v - intercept) / slope);
            if (stored >= 32768.0) v = static_cast<float>(v - 65536.0 * slope);
        }
    }

    // After Update the reader caches the position of the last slice it read: VTK's last.
    const float* last = reader->GetImagePositionPatient();
    const auto normal = sliceNormal(reader->GetImageOrientationPatient());
    const double back = descending ? 0.0 : (volume.dims[2] - 1) * volume.spacing[2];
    for (int a = 0; a < 3; ++a) volume.origin[a] = last[a] - back * normal[a];
    return volume;
}

}  // namespace tfs::io_detail
