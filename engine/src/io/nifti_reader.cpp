#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageReader.h>
#include <vtkPointData.h>

#include <cmath>

#include "raw_data.h"
#include "readers.h"
#include "tfs/core/error.h"
#include "vtk_support.h"

namespace tfs::io_detail {

namespace {

// The volume is axis-aligned, so only a pure translation of the sform/qform can become its
// origin; a rotated or flipped frame keeps VTK's origin.
bool translationOnly(vtkMatrix4x4* m, const std::array<double, 3>& spacing) {
    if (!m) return false;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const double expected = r == c ? 1.0 : 0.0;
            if (std::abs(m->GetElement(r, c) - expected) > 1e-6 * std::max(1.0, spacing[c]))
                return false;
        }
    return true;
}

}  // namespace

Volume readNifti(const std::filesystem::path& path) {
    const std::string file = displayName(path);
    fileSize(path);
    auto reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
    {
        VtkMessageCapture capture;
        if (!reader->CanReadFile(file.c_str()))
            throw InputError(file, "is not a NIfTI file (no valid NIfTI-1/2 header)");
    }
    reader->SetFileName(file.c_str());
    updateReader(reader, file, "cannot read NIfTI data");
    if (reader->GetTimeDimension() > 1)
        throw InputError(file, "holds " + std::to_string(reader->GetTimeDimension()) +
                                   " time points; only 3-D scalar volumes are supported");
    vtkImageData* image = reader->GetOutput();
    Volume volume = toVolume(image, image->GetPointData()->GetScalars(), file);

    // scl_slope = 0 means "no scaling" in NIfTI.
    double slope = reader->GetRescaleSlope();
    const double intercept = reader->GetRescaleIntercept();
    if (slope == 0.0 || !std::isfinite(slope)) slope = 1.0;
    if (slope != 1.0 || intercept != 0.0)
        for (float& v : volume.data) v = static_cast<float>(v * slope + intercept);

    vtkMatrix4x4* frame =
        reader->GetSFormMatrix() ? reader->GetSFormMatrix() : reader->GetQFormMatrix();
    if (translationOnly(frame, volume.spacing))
        for (int a = 0; a < 3; ++a) volume.origin[a] += frame->GetElement(a, 3);
    return volume;
}

}  // namespace tfs::io_detail
