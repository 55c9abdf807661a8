#include "vtk_support.h"

#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkType.h>

#include <cstring>

#include "tfs/core/error.h"
#include "tfs/core/huge_pages.h"

namespace tfs::io_detail {

vtkStandardNewMacro(CaptureWindow);

namespace {

std::mutex& vtkOutputMutex() {
    static std::mutex mutex;
    return mutex;
}

// VTK's text is "ERROR: In <source file>, line N\n<Class> (0x...): <message>\n\n"; keep
// "<Class>: <message>" on one line.
std::string condense(const char* text) {
    std::string s = text ? text : "";
    if (auto pos = s.find('\n'); s.rfind("ERROR: In ", 0) == 0 && pos != std::string::npos)
        s.erase(0, pos + 1);
    if (auto open = s.find(" (0x"); open != std::string::npos) {
        if (auto close = s.find("): ", open); close != std::string::npos)
            s.replace(open, close + 3 - open, ": ");
    }
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

template <typename T>
void copyRows(const T* src, const std::array<int, 3>& dims, bool flipY, bool flipZ, float* dst) {
    const std::size_t nx = dims[0];
    for (int k = 0; k < dims[2]; ++k) {
        const int srcSlice = flipZ ? dims[2] - 1 - k : k;
        for (int j = 0; j < dims[1]; ++j) {
            const int srcRow = flipY ? dims[1] - 1 - j : j;
            const T* in = src + (static_cast<std::size_t>(srcSlice) * dims[1] + srcRow) * nx;
            float* out = dst + (static_cast<std::size_t>(k) * dims[1] + j) * nx;
            for (std::size_t i = 0; i < nx; ++i) out[i] = static_cast<float>(in[i]);
        }
    }
}

}  // namespace

void CaptureWindow::DisplayErrorText(const char* text) { errors.push_back(condense(text)); }

VtkMessageCapture::VtkMessageCapture()
    : lock_(vtkOutputMutex()),
      previous_(vtkOutputWindow::GetInstance()),
      window_(vtkSmartPointer<CaptureWindow>::New()),
      // vtkLogger has no getter for its stderr level; the cutoff equals it unless other sinks
      // were added.
      loggerLevel_(vtkLogger::GetCurrentVerbosityCutoff()) {
    vtkOutputWindow::SetInstance(window_);
    // VTK 9 logs each error through vtkLogger as well as the output window.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkMessageCapture::~VtkMessageCapture() {
    vtkLogger::SetStderrVerbosity(static_cast<vtkLogger::Verbosity>(loggerLevel_));
    vtkOutputWindow::SetInstance(previous_);
}

void updateReader(vtkAlgorithm* reader, const std::string& file, const std::string& what) {
    VtkMessageCapture capture;
    reader->Update();
    const unsigned long code = reader->GetErrorCode();
    if (!capture.errors().empty())
        throw InputError(file, what + " (" + capture.errors().front() + ")");
    if (code != vtkErrorCode::NoError)
        throw InputError(file, what + " (" + vtkErrorCode::GetStringFromErrorCode(code) + ")");
}

ScalarType scalarTypeOf(vtkDataArray* array, const std::string& file) {
    switch (array->GetDataType()) {
        case VTK_UNSIGNED_CHAR:
            return ScalarType::UInt8;
        case VTK_CHAR:
        case VTK_SIGNED_CHAR:
            return ScalarType::Int8;
        case VTK_UNSIGNED_SHORT:
            return ScalarType::UInt16;
        case VTK_SHORT:
            return ScalarType::Int16;
        case VTK_UNSIGNED_INT:
            return ScalarType::UInt32;
        case VTK_INT:
            return ScalarType::Int32;
        case VTK_FLOAT:
            return ScalarType::Float32;
        case VTK_DOUBLE:
            return ScalarType::Float64;
        default:
            throw InputError(file, std::string("unsupported scalar type '") +
                                       array->GetDataTypeAsString() + "'");
    }
}

Volume toVolume(vtkImageData* image, vtkDataArray* scalars, const std::string& file, bool flipY,
                bool flipZ) {
    if (!image || !scalars) throw InputError(file, "holds no scalar voxel data");
    if (scalars->GetNumberOfComponents() != 1)
        throw InputError(file, "holds " + std::to_string(scalars->GetNumberOfComponents()) +
                                   "-component (vector) voxels; only scalar volumes are supported");
    Volume volume;
    volume.source = file;
    volume.sourceType = scalarTypeOf(scalars, file);
    int extent[6];
    image->GetExtent(extent);
    double spacing[3], origin[3];
    image->GetSpacing(spacing);
    image->GetOrigin(origin);
    for (int a = 0; a < 3; ++a) {
        volume.dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
        volume.spacing[a] = spacing[a];
        // An extent need not start at 0; fold its start into the origin.
        volume.origin[a] = origin[a] + extent[2 * a] * spacing[a];
    }
    if (volume.dims[0] < 1 || volume.dims[1] < 1 || volume.dims[2] < 1)
        throw InputError(file, "holds no voxels");
    if (static_cast<std::size_t>(scalars->GetNumberOfTuples()) != volume.voxelCount())
        throw InputError(file, "holds " + std::to_string(scalars->GetNumberOfTuples()) +
                                   " voxels, dimensions need " +
                                   std::to_string(volume.voxelCount()));
    resizeForWriting(volume.data, volume.voxelCount());
    void* raw = scalars->GetVoidPointer(0);
    float* out = volume.data.data();
    switch (scalars->GetDataType()) {
        case VTK_UNSIGNED_CHAR:
            copyRows(static_cast<unsigned char*>(raw), volume.dims, flipY, flipZ, out);
            break;
        case VTK_CHAR:
            copyRows(static_cast<char*>(raw), volume.dims, flipY, flipZ, out);
            break;
        case VTK_SIGNED_CHAR:
            copyRows(static_cast<signed char*>(raw), volume.dims, flipY, flipZ, out);
            break;
        case VTK_UNSIGNED_SHORT:
            copyRows(static_cast<unsigned short*>(raw), volume.dims, flipY, flipZ, out);
            break;
        case VTK_SHORT:
            copyRows(static_cast<short*>(raw), volume.dims, flipY, flipZ, out);
            break;
        case VTK_UNSIGNED_INT:
            copyRows(static_cast<unsigned int*>(raw), volume.dims, flipY, flipZ, out);
            break;
        case VTK_INT:
            copyRows(static_cast<int*>(raw), volume.dims, flipY, flipZ, out);
            break;
        case VTK_FLOAT:
            copyRows(static_cast<float*>(raw), volume.dims, flipY, flipZ, out);
            break;
        case VTK_DOUBLE:
            copyRows(static_cast<double*>(raw), volume.dims, flipY, flipZ, out);
            break;
        default:
            break;  // scalarTypeOf has thrown already
    }
    return volume;
}

}  // namespace tfs::io_detail
