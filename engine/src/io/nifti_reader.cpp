#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageReader.h>
#include <vtkPointData.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "raw_data.h"
#include "readers.h"
#include "tfs/core/error.h"
#include "vtk_support.h"

namespace tfs::io_detail {

namespace {

// The sform/qform (VTK's matrices map index x spacing to RAS mm) as the patient frame in LPS:
// axes from its columns, origin from its translation. False when the matrix is degenerate.
bool toPatientFrame(vtkMatrix4x4* m, Volume& volume) {
    if (!m) return false;
    std::array<std::array<double, 3>, 3> axes{};
    std::array<double, 3> origin{};
    static constexpr double kToLps[3] = {-1.0, -1.0, 1.0};
    for (int a = 0; a < 3; ++a) {
        double norm2 = 0.0;
        for (int r = 0; r < 3; ++r) norm2 += m->GetElement(r, a) * m->GetElement(r, a);
        if (!(norm2 > 1e-12) || !std::isfinite(norm2)) return false;
        for (int r = 0; r < 3; ++r) axes[a][r] = kToLps[r] * m->GetElement(r, a) / std::sqrt(norm2);
    }
    for (int r = 0; r < 3; ++r) {
        double o = m->GetElement(r, 3);
        for (int a = 0; a < 3; ++a) o += m->GetElement(r, a) * volume.origin[a];
        origin[r] = kToLps[r] * o;
        if (!std::isfinite(origin[r])) return false;
    }
    volume.axes = axes;
    volume.origin = origin;
    volume.orientationKnown = true;
    return true;
}

std::string compact(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

template <class T>
T field(const std::vector<unsigned char>& h, std::size_t offset, bool swap) {
    T v;
    unsigned char b[sizeof(T)];
    std::memcpy(b, h.data() + offset, sizeof(T));
    if (swap)
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&v, b, sizeof(T));
    return v;
}

// The header checked before VTK reads it: vtkNIFTIImageReader crashes on an unknown datatype and
// accepts a zero voxel size or an infinite scale as if they were fine. gzread reads plain and
// gzip-compressed files alike.
void checkNiftiHeader(const std::filesystem::path& path, const std::string& file) {
    std::vector<unsigned char> h(540, 0);
    gzFile in = gzopen(path.string().c_str(), "rb");
    if (!in) throw InputError(file, "cannot be opened");
    const int got = gzread(in, h.data(), static_cast<unsigned>(h.size()));
    gzclose(in);
    if (got < 348) throw InputError(file, "is not a NIfTI file (shorter than a NIfTI header)");
    const auto size = field<std::int32_t>(h, 0, false);
    const auto swapped = field<std::int32_t>(h, 0, true);
    const bool v2 = size == 540 || swapped == 540;
    const bool swap = size != 348 && size != 540;
    if (!v2 && size != 348 && swapped != 348)
        throw InputError(file, "is not a NIfTI file (sizeof_hdr is " + std::to_string(size) +
                                   ", not 348 or 540)");
    if (v2 && got < 540)
        throw InputError(file, "is not a NIfTI file (shorter than a NIfTI-2 header)");
    const char* magic = reinterpret_cast<const char*>(h.data() + (v2 ? 4 : 344));
    if (std::memcmp(magic, v2 ? "n+2" : "n+1", 3) != 0 &&
        std::memcmp(magic, v2 ? "ni2" : "ni1", 3) != 0)
        throw InputError(file, "is not a NIfTI file (no n+1 / ni1 / n+2 / ni2 magic)");
    const int datatype = field<std::int16_t>(h, v2 ? 12 : 70, swap);
    const int bitpix = field<std::int16_t>(h, v2 ? 14 : 72, swap);
    struct Type {
        int code, bits;
    };
    static const Type known[] = {{2, 8},   {4, 16},   {8, 32},   {16, 32},   {64, 64},
                                 {256, 8}, {512, 16}, {768, 32}, {1024, 64}, {1280, 64}};
    const Type* type = nullptr;
    for (const Type& t : known)
        if (t.code == datatype) type = &t;
    if (!type)
        throw InputError(file, "NIfTI datatype " + std::to_string(datatype) +
                                   " is not a scalar type tfstudio reads (integers of 8-64 "
                                   "bits, float32, float64)");
    if (bitpix != type->bits)
        throw InputError(file, "NIfTI bitpix " + std::to_string(bitpix) +
                                   " does not match datatype " + std::to_string(datatype) + " (" +
                                   std::to_string(type->bits) + " bits)");
    double dim[8], pixdim[8];
    for (int i = 0; i < 8; ++i) {
        dim[i] = v2 ? double(field<std::int64_t>(h, 16 + 8 * i, swap))
                    : double(field<std::int16_t>(h, 40 + 2 * i, swap));
        pixdim[i] = v2 ? field<double>(h, 104 + 8 * i, swap) : field<float>(h, 76 + 4 * i, swap);
    }
    if (dim[0] < 1 || dim[0] > 7)
        throw InputError(file, "NIfTI dim[0] (the number of dimensions) is " +
                                   std::to_string(int(dim[0])) + ", not 1 to 7");
    for (int i = 1; i <= std::min(3, int(dim[0])); ++i) {
        if (dim[i] < 1)
            throw InputError(file, "NIfTI dim[" + std::to_string(i) + "] is " + compact(dim[i]) +
                                       ", not positive");
        if (!(pixdim[i] > 0) || !std::isfinite(pixdim[i]))
            throw InputError(file, "NIfTI voxel size pixdim[" + std::to_string(i) + "] is " +
                                       compact(pixdim[i]) + ", not a positive number");
    }
    // The data the header declares must be in the file before VTK allocates it (a 600-byte
    // file declared 57 GB to the fuzzer): exactly for plain files, within deflate's 1032:1
    // for gzip ones.
    long double voxels = 1;
    for (int i = 1; i <= int(dim[0]); ++i) voxels *= dim[i] < 1 ? 1 : dim[i];
    const long double bytes = voxels * (type->bits / 8);
    const std::uintmax_t onDisk = fileSize(path);
    std::FILE* raw = std::fopen(path.c_str(), "rb");
    unsigned char head2[2] = {0, 0};
    if (raw) {
        if (std::fread(head2, 1, 2, raw) != 2) head2[0] = 0;
        std::fclose(raw);
    }
    const bool gzip = head2[0] == 0x1f && head2[1] == 0x8b;
    const double voxOffset =
        v2 ? double(field<std::int64_t>(h, 168, swap)) : double(field<float>(h, 108, swap));
    if (!gzip && static_cast<long double>(std::max(voxOffset, 0.0)) + bytes >
                     static_cast<long double>(onDisk))
        throw InputError(file, "NIfTI header declares " + compact(double(bytes)) +
                                   " bytes of voxels, the file holds " + std::to_string(onDisk) +
                                   " bytes in all");
    if (gzip && bytes > 1100.0L * static_cast<long double>(onDisk))
        throw InputError(file, "gzip data of " + std::to_string(onDisk) +
                                   " bytes cannot hold the " + compact(double(bytes)) +
                                   " bytes of voxels its header declares");
    const double slope = v2 ? field<double>(h, 176, swap) : field<float>(h, 112, swap);
    const double inter = v2 ? field<double>(h, 184, swap) : field<float>(h, 116, swap);
    if (!std::isfinite(slope) || !std::isfinite(inter))
        throw InputError(file, "NIfTI intensity scale (scl_slope, scl_inter) is not finite");
    // A frame in use must be finite: VTK would hand its NaNs on as the volume's geometry.
    const int qformCode =
        v2 ? field<std::int32_t>(h, 344, swap) : field<std::int16_t>(h, 252, swap);
    const int sformCode =
        v2 ? field<std::int32_t>(h, 348, swap) : field<std::int16_t>(h, 254, swap);
    const auto finiteRun = [&](std::size_t offset, int count) {
        for (int i = 0; i < count; ++i) {
            const double v =
                v2 ? field<double>(h, offset + 8 * i, swap) : field<float>(h, offset + 4 * i, swap);
            if (!std::isfinite(v)) return false;
        }
        return true;
    };
    if (qformCode > 0 && !finiteRun(v2 ? 352 : 256, 6))
        throw InputError(file, "NIfTI qform (quatern_b..qoffset_z) holds a non-finite number");
    if (sformCode > 0 && !finiteRun(v2 ? 400 : 280, 12))
        throw InputError(file, "NIfTI sform (srow_x, srow_y, srow_z) holds a non-finite number");
}

}  // namespace

Volume readNifti(const std::filesystem::path& path) {
    const std::string file = displayName(path);
    fileSize(path);
    checkNiftiHeader(path, file);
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
    toPatientFrame(frame, volume);
    return volume;
}

}  // namespace tfs::io_detail
