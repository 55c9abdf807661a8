#include "tfs/io/volume_io.h"

#include <new>
#include <string_view>

#include "raw_data.h"
#include "readers.h"
#include "tfs/core/error.h"
#include "tfs/io/dicom.h"

namespace tfs {

namespace fs = std::filesystem;

namespace {

bool endsWith(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

bool knownExtension(const fs::path& path) {
    const std::string name = io_detail::lowerCase(path.filename().string());
    for (const char* ext : {".nrrd", ".nhdr", ".mhd", ".mha", ".nii", ".nii.gz", ".vti"})
        if (endsWith(name, ext)) return true;
    return false;
}

Volume readByExtension(const fs::path& path) {
    const std::string name = io_detail::lowerCase(path.filename().string());
    if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr")) return io_detail::readNrrd(path);
    if (endsWith(name, ".mhd") || endsWith(name, ".mha")) return io_detail::readMetaImage(path);
    if (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) return io_detail::readNifti(path);
    if (endsWith(name, ".vti")) return io_detail::readVtkXmlImage(path);
    const std::string file = io_detail::displayName(path);
    if (endsWith(name, ".raw") || endsWith(name, ".dat"))
        throw InputError(file, "headerless raw data needs a layout (dimensions and type)");
    const std::string ext = path.extension().string();
    throw InputError(file, "unknown extension '" + ext +
                               "' (reads .nrrd, .nhdr, .mhd, .mha, .nii, .nii.gz, .vti, a DICOM "
                               "folder, or raw data with a layout)");
}

}  // namespace

Volume loadVolume(const fs::path& path, const std::optional<RawLayout>& raw) {
    LoadOptions options;
    options.raw = raw;
    return loadVolume(path, options);
}

Volume loadVolume(const fs::path& path, const LoadOptions& options) {
    const auto& raw = options.raw;
    const std::string file = io_detail::displayName(path);
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (ec || !fs::exists(status)) throw InputError(file, "file not found");
    Volume volume;
    try {
        if (raw)
            volume = io_detail::readRaw(path, *raw);
        else if (fs::is_directory(status) || (!knownExtension(path) && isDicomPath(path)))
            volume = io_detail::readDicomSeries(path, options.series);
        else
            volume = readByExtension(path);
    } catch (const std::bad_alloc&) {
        // Readers check sizes against the file first, but VTK's allocate from the header alone.
        throw InputError(file, "not enough memory for the volume its header describes");
    }
    volume.source = file;
    makeRightHanded(volume);
    validate(volume);
    return volume;
}

}  // namespace tfs
