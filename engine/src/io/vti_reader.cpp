#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cctype>
#include <fstream>

#include "raw_data.h"
#include "readers.h"
#include "tfs/core/error.h"
#include "vtk_support.h"

namespace tfs::io_detail {

namespace {

// vtkXMLImageDataReader fills the missing part of truncated appended data with zeros and
// reports nothing. Appended data precede the closing tags, so a cut file lacks "</VTKFile>".
bool endsWithClosingTag(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const auto size = static_cast<std::streamoff>(in.tellg());
    const std::streamoff tail = std::min<std::streamoff>(size, 256);
    std::string text(static_cast<std::size_t>(tail), '\0');
    in.seekg(size - tail);
    in.read(text.data(), tail);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    return text.size() >= 10 && text.compare(text.size() - 10, 10, "</VTKFile>") == 0;
}

}  // namespace

Volume readVtkXmlImage(const std::filesystem::path& path) {
    const std::string file = displayName(path);
    fileSize(path);
    auto reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
    {
        VtkMessageCapture capture;
        if (!reader->CanReadFile(file.c_str()))
            throw InputError(file, "is not a VTK XML image file (no <VTKFile type=\"ImageData\">)");
    }
    if (!endsWithClosingTag(path))
        throw InputError(file, "VTK XML image file is truncated (no closing </VTKFile> tag)");
    reader->SetFileName(file.c_str());
    updateReader(reader, file, "cannot read VTK XML image data");
    vtkImageData* image = reader->GetOutput();
    vtkPointData* points = image->GetPointData();
    // Files written without an active-scalars attribute still hold the data as the first array.
    vtkDataArray* scalars = points->GetScalars();
    if (!scalars && points->GetNumberOfArrays() > 0) scalars = points->GetArray(0);
    return toVolume(image, scalars, file);
}

}  // namespace tfs::io_detail
