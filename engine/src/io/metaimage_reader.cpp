// MetaImage (.mhd/.mha) is parsed here rather than by vtkMetaImageReader: MetaIO reports short
// data files only by printing to std::cerr, and VTK then hands back a partly filled volume.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "raw_data.h"
#include "readers.h"
#include "tfs/core/error.h"

namespace tfs::io_detail {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 16;

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

struct MetaHeader {
    std::map<std::string, std::string> fields;  // lower-cased key -> value
    std::uintmax_t localDataOffset = 0;         // just past the ElementDataFile line
};

// Reads "Key = Value" lines up to ElementDataFile, which MetaIO requires to be the last field.
MetaHeader readHeader(const fs::path& path) {
    const std::string file = displayName(path);
    fileSize(path);
    std::ifstream in(path, std::ios::binary);
    MetaHeader header;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (static_cast<std::size_t>(in.tellg()) > kMaxHeaderBytes)
            throw InputError(file, "is not a MetaImage file (no ElementDataFile in the header)");
        if (trim(line).empty()) continue;
        const auto eq = line.find('=');
        const bool printable = std::all_of(line.begin(), line.end(), [](char c) {
            return c == '\t' || c == '\r' || (c >= 32 && c < 127);
        });
        if (eq == std::string::npos || !printable || trim(line.substr(0, eq)).empty())
            throw InputError(file, "is not a MetaImage file (line " + std::to_string(number) +
                                       " is not 'Key = Value')");
        const std::string key = lowerCase(trim(line.substr(0, eq)));
        header.fields[key] = trim(line.substr(eq + 1));
        if (key == "elementdatafile") {
            header.localDataOffset = static_cast<std::uintmax_t>(in.tellg());
            return header;
        }
    }
    throw InputError(file, "is not a MetaImage file (no ElementDataFile in the header)");
}

ScalarType metaType(const std::string& value, const std::string& file) {
    static const std::map<std::string, ScalarType> types = {
        {"MET_UCHAR", ScalarType::UInt8},   {"MET_CHAR", ScalarType::Int8},
        {"MET_USHORT", ScalarType::UInt16}, {"MET_SHORT", ScalarType::Int16},
        {"MET_UINT", ScalarType::UInt32},   {"MET_INT", ScalarType::Int32},
        {"MET_ULONG", ScalarType::UInt32},  {"MET_LONG", ScalarType::Int32},  // 4 bytes in MetaIO
        {"MET_FLOAT", ScalarType::Float32}, {"MET_DOUBLE", ScalarType::Float64}};
    if (auto it = types.find(value); it != types.end()) return it->second;
    if (value.find("_ARRAY") != std::string::npos)
        throw InputError(file, "holds vector voxels (ElementType " + value +
                                   "); only scalar volumes are supported");
    throw InputError(file, "unsupported MetaImage ElementType '" + value + "'");
}

std::vector<double> numbers(const std::string& text, const std::string& file,
                            const std::string& key) {
    std::istringstream in(text);
    std::vector<double> out;
    for (std::string word; in >> word;) {
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0')
            throw InputError(file, "bad number '" + word + "' in MetaImage field " + key);
        out.push_back(v);
    }
    return out;
}

bool isTrue(const std::string& value) {
    const std::string v = lowerCase(value);
    return v == "true" || v == "1" || v == "yes";
}

}  // namespace

Volume readMetaImage(const fs::path& path) {
    const std::string file = displayName(path);
    const MetaHeader header = readHeader(path);
    const auto field = [&](std::initializer_list<const char*> keys) -> std::optional<std::string> {
        for (const char* k : keys)
            if (auto it = header.fields.find(k); it != header.fields.end()) return it->second;
        return std::nullopt;
    };
    const auto required = [&](const char* key, const char* name) {
        auto v = field({key});
        if (!v) throw InputError(file, std::string("MetaImage header lacks ") + name);
        return *v;
    };

    if (auto type = field({"objecttype"}); type && lowerCase(*type) != "image")
        throw InputError(file, "MetaImage object is a '" + *type + "', not an Image");
    Volume volume;
    volume.source = file;
    volume.sourceType = metaType(required("elementtype", "ElementType"), file);
    const std::string ndimsText = required("ndims", "NDims");
    const auto ndims = numbers(ndimsText, file, "NDims");
    if (ndims.size() != 1 || !(ndims[0] >= 1 && ndims[0] <= 16) || std::floor(ndims[0]) != ndims[0])
        throw InputError(file, "MetaImage NDims must be a whole number, got '" + ndimsText + "'");
    const auto n = static_cast<std::size_t>(ndims[0]);
    const auto sizes = numbers(required("dimsize", "DimSize"), file, "DimSize");
    if (sizes.size() != n)
        throw InputError(file, "MetaImage DimSize lists " + std::to_string(sizes.size()) +
                                   " sizes for NDims " + std::to_string(n));
    if (n != 3 && !(n == 4 && sizes[3] == 1.0))
        throw InputError(
            file, "holds " + std::to_string(n) + "-D data; only 3-D scalar volumes are supported");
    for (double d : sizes)
        if (!(d >= 1 && d <= std::numeric_limits<int>::max()) || std::floor(d) != d)
            throw InputError(file, "MetaImage DimSize values must be whole numbers >= 1");
    if (auto channels = field({"elementnumberofchannels"});
        channels && std::atoi(channels->c_str()) != 1)
        throw InputError(file, "holds " + *channels +
                                   "-component (vector) voxels; only scalar volumes are supported");
    const auto spacing =
        numbers(field({"elementspacing", "elementsize"}).value_or(""), file, "ElementSpacing");
    const auto origin =
        numbers(field({"offset", "origin", "position"}).value_or(""), file, "Offset");
    if (!spacing.empty() && spacing.size() != n)
        throw InputError(file, "MetaImage ElementSpacing lists " + std::to_string(spacing.size()) +
                                   " values for NDims " + std::to_string(n));
    if (!origin.empty() && origin.size() != n)
        throw InputError(file, "MetaImage Offset lists " + std::to_string(origin.size()) +
                                   " values for NDims " + std::to_string(n));
    // TransformMatrix (ITK: the direction of each axis in turn, LPS).
    const auto matrix = numbers(field({"transformmatrix", "rotation", "orientation"}).value_or(""),
                                file, "TransformMatrix");
    if (matrix.size() == 9 && n == 3) {
        volume.orientationKnown = true;
        for (int a = 0; a < 3; ++a) {
            double norm2 = 0.0;
            for (int c = 0; c < 3; ++c) norm2 += matrix[3 * a + c] * matrix[3 * a + c];
            if (!(norm2 > 0.0) || !std::isfinite(norm2)) volume.orientationKnown = false;
            for (int c = 0; c < 3 && norm2 > 0.0; ++c)
                volume.axes[a][c] = matrix[3 * a + c] / std::sqrt(norm2);
        }
        if (!volume.orientationKnown) volume.axes = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    }
    for (std::size_t a = 0; a < 3; ++a) {
        volume.dims[a] = static_cast<int>(sizes[a]);
        if (a < spacing.size()) volume.spacing[a] = spacing[a];
        if (a < origin.size()) volume.origin[a] = origin[a];
    }
    const std::size_t count =
        expectedBytes(volume.dims, volume.sourceType, file) / byteSize(volume.sourceType);

    const std::string dataName = required("elementdatafile", "ElementDataFile");
    if (dataName.rfind("LIST", 0) == 0 || dataName.find('%') != std::string::npos)
        throw InputError(file, "multi-file MetaImage data ('" + dataName + "') is not supported");
    const bool local = dataName == "LOCAL";
    const fs::path dataFile = local ? path : path.parent_path() / fs::path(dataName);
    const bool bigEndian =
        isTrue(field({"binarydatabyteordermsb", "elementbyteordermsb"}).value_or("false"));
    const bool binary = isTrue(field({"binarydata"}).value_or("true"));
    const bool compressed = isTrue(field({"compresseddata"}).value_or("false"));
    const std::string headerSizeText = field({"headersize"}).value_or("0");
    char* headerSizeEnd = nullptr;
    const long long headerSize = std::strtoll(headerSizeText.c_str(), &headerSizeEnd, 10);
    if (headerSizeEnd == headerSizeText.c_str() || *headerSizeEnd != '\0' || headerSize < -1)
        throw InputError(
            file, "MetaImage HeaderSize must be -1 or a byte count, got '" + headerSizeText + "'");
    std::uintmax_t offset = local ? header.localDataOffset : 0;
    try {
        if (!binary) {
            readAsciiVoxels(dataFile, offset, count, volume.data);
        } else if (compressed) {
            inflateVoxels(dataFile, offset, 0, count, volume.sourceType, bigEndian, volume.data);
        } else {
            const std::size_t bytes = count * byteSize(volume.sourceType);
            if (headerSize == -1) {  // the data are the last bytes of the file
                const std::uintmax_t size = fileSize(dataFile);
                offset = size >= bytes ? size - bytes : 0;
            } else {
                offset += static_cast<std::uintmax_t>(std::max(0LL, headerSize));
            }
            readVoxels(dataFile, offset, count, volume.sourceType, bigEndian, true, volume.data);
        }
    } catch (const InputError& e) {
        if (local) throw;
        throw InputError(file, std::string("data file ") + e.what());  // name the header too
    }
    return volume;
}

}  // namespace tfs::io_detail
