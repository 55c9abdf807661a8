#include <fstream>
#include <limits>

#include "nrrd_header.h"
#include "raw_data.h"
#include "readers.h"
#include "tfs/core/error.h"

namespace tfs::io_detail {

namespace fs = std::filesystem;

namespace {

// Offset just past `lines` newlines from `offset` ('line skip' counts lines of the data file).
std::uintmax_t skipLines(const fs::path& path, std::uintmax_t offset, long long lines) {
    if (lines == 0) return offset;
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(offset));
    for (long long i = 0; i < lines; ++i) {
        in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
        if (!in) throw InputError(displayName(path), "ends within the NRRD 'line skip' lines");
    }
    return static_cast<std::uintmax_t>(in.tellg());
}

std::vector<float> readData(const NrrdHeader& h, const std::string& file) {
    const std::size_t count = expectedBytes(h.dims, h.type, file) / byteSize(h.type);
    const std::size_t bytes = count * byteSize(h.type);
    std::uintmax_t offset = skipLines(h.dataFile, h.dataOffset, h.lineSkip);
    std::vector<float> values;
    if (h.encoding == NrrdEncoding::Ascii) {
        readAsciiVoxels(h.dataFile, offset, count, values);
        return values;
    }
    if (h.encoding == NrrdEncoding::Gzip) {
        // A byte skip applies to the decompressed stream.
        inflateVoxels(h.dataFile, offset, static_cast<std::size_t>(h.byteSkip), count, h.type,
                      h.bigEndian, values);
    } else if (h.byteSkip == -1) {
        const std::uintmax_t size = fileSize(h.dataFile);
        if (size < offset + bytes)
            throw InputError(displayName(h.dataFile),
                             "holds " + std::to_string(size > offset ? size - offset : 0) +
                                 " bytes, dimensions and type need " + std::to_string(bytes));
        readVoxels(h.dataFile, size - bytes, count, h.type, h.bigEndian, true, values);
    } else {
        offset += static_cast<std::uintmax_t>(h.byteSkip);
        readVoxels(h.dataFile, offset, count, h.type, h.bigEndian, true, values);
    }
    return values;
}

}  // namespace

Volume readNrrd(const fs::path& path) {
    const std::string file = displayName(path);
    const NrrdHeader header = parseNrrdHeader(path);
    Volume volume;
    volume.dims = header.dims;
    volume.spacing = header.spacing;
    volume.origin = header.origin;
    volume.axes = header.axes;
    volume.orientationKnown = header.orientationKnown;
    volume.sourceType = header.type;
    volume.source = file;
    if (header.dataFile == path) {
        volume.data = readData(header, file);
        return volume;
    }
    try {
        volume.data = readData(header, file);
    } catch (const InputError& e) {
        // Name the header too: it is the file the user gave.
        throw InputError(file, std::string("data file ") + e.what());
    }
    return volume;
}

}  // namespace tfs::io_detail
