#include "raw_data.h"
#include "readers.h"

namespace tfs::io_detail {

Volume readRaw(const std::filesystem::path& path, const RawLayout& layout) {
    const std::string file = displayName(path);
    expectedBytes(layout.dims, layout.type, file);  // positive dims, no overflow
    // Headerless data has nothing else to check against: a file of any other size means the
    // layout is wrong, so demand an exact match.
    Volume volume;
    volume.dims = layout.dims;
    volume.spacing = layout.spacing;
    volume.sourceType = layout.type;
    volume.source = file;
    readVoxels(path, layout.headerBytes, volume.voxelCount(), layout.type, layout.bigEndian, true,
               volume.data);
    return volume;
}

}  // namespace tfs::io_detail
