#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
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

std::string attribute(const std::string& element, const std::string& name) {
    const std::string key = " " + name + "=\"";
    const auto at = element.find(key);
    if (at == std::string::npos) return {};
    const auto start = at + key.size();
    const auto end = element.find('"', start);
    return end == std::string::npos ? std::string() : element.substr(start, end - start);
}

std::size_t typeBytes(const std::string& type) {
    for (const auto& [name, bytes] : {std::pair<const char*, std::size_t>{"Int8", 1},
                                      {"UInt8", 1},
                                      {"Int16", 2},
                                      {"UInt16", 2},
                                      {"Int32", 4},
                                      {"UInt32", 4},
                                      {"Int64", 8},
                                      {"UInt64", 8},
                                      {"Float32", 4},
                                      {"Float64", 8}})
        if (type == name) return bytes;
    return 0;
}

// VTK takes raw appended data at the word of its block header: a header claiming 4 GB for a
// 60-voxel array is read as whatever follows. Checked here for the first appended array of
// uncompressed raw data (what VTK writes with EncodeAppendedData off): its header must give
// exactly the bytes the extent needs, and the file must hold them.
void checkRawAppendedBlock(const std::filesystem::path& path, const std::string& file) {
    std::ifstream in(path, std::ios::binary);
    std::string head(1 << 16, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    const auto vtkFile = head.find("<VTKFile");
    const auto appended = head.find("<AppendedData");
    if (vtkFile == std::string::npos || appended == std::string::npos) return;
    const std::string root = head.substr(vtkFile, head.find('>', vtkFile) - vtkFile);
    const std::string block = head.substr(appended, head.find('>', appended) - appended);
    if (attribute(block, "encoding") != "raw" || !attribute(root, "compressor").empty()) return;
    const auto array = head.find("<DataArray");
    const auto extentAt = head.find("WholeExtent=\"");
    if (array == std::string::npos || extentAt == std::string::npos) return;
    const std::string element = head.substr(array, head.find('>', array) - array);
    if (attribute(element, "format") != "appended") return;
    long long e[6];
    if (std::sscanf(head.c_str() + extentAt, "WholeExtent=\"%lld %lld %lld %lld %lld %lld", &e[0],
                    &e[1], &e[2], &e[3], &e[4], &e[5]) != 6)
        return;
    const std::size_t bytes = typeBytes(attribute(element, "type"));
    const std::string comps = attribute(element, "NumberOfComponents");
    const long long components = comps.empty() ? 1 : std::atoll(comps.c_str());
    if (bytes == 0 || components < 1) return;
    long double need = static_cast<long double>(bytes) * components;
    for (int a = 0; a < 3; ++a) need *= static_cast<long double>(e[2 * a + 1] - e[2 * a] + 1);
    const bool wide = attribute(root, "header_type") == "UInt64";
    const bool big = attribute(root, "byte_order") == "BigEndian";
    const auto underscore = head.find('_', appended + block.size());
    if (underscore == std::string::npos) return;
    const auto start =
        underscore + 1 + std::strtoull(attribute(element, "offset").c_str(), nullptr, 10);
    const std::size_t headerBytes = wide ? 8 : 4;
    unsigned char raw[8] = {};
    in.clear();
    in.seekg(static_cast<std::streamoff>(start));
    if (!in.read(reinterpret_cast<char*>(raw), static_cast<std::streamsize>(headerBytes)))
        throw InputError(file, "VTK XML appended data ends before its first block header");
    unsigned long long claimed = 0;
    for (std::size_t i = 0; i < headerBytes; ++i)
        claimed |= static_cast<unsigned long long>(raw[big ? headerBytes - 1 - i : i]) << (8 * i);
    if (static_cast<long double>(claimed) != need)
        throw InputError(file, "VTK XML appended block claims " + std::to_string(claimed) +
                                   " bytes; the extent and type need " +
                                   std::to_string(static_cast<unsigned long long>(need)));
    if (static_cast<long double>(start + headerBytes) + need >
        static_cast<long double>(std::filesystem::file_size(path)))
        throw InputError(file, "VTK XML appended data is shorter than its block header says");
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
    checkRawAppendedBlock(path, file);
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
