// Fuzzes a volume reader chosen at build time (TFS_FUZZ_EXTENSION: ".nrrd", ".mhd", ".nii"):
// the bytes become a file of that type, which is loaded and, when it loads, rendered small, so
// the extreme values and geometries a header can declare reach the renderer as well.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "tfs/core/error.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/tf_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const auto path = tfs::fuzz::scratchFile(TFS_FUZZ_EXTENSION);
    static const tfs::TransferFunction tf = tfs::parseTransferFunction(
        R"([{"RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1],
                 "Points": [0, 0, 0.5, 0, 1, 0.5, 0.5, 0]}])",
        "fuzz TF");
    tfs::fuzz::writeFile(path, data, size);
    try {
        const tfs::Volume volume = tfs::loadVolume(path);
        const tfs::PreparedVolume prepared(volume);
        tfs::RenderSettings settings;
        settings.width = settings.height = 16;
        settings.threads = 1;
        (void)tfs::render(prepared, tf, tfs::Camera{}, settings);
    } catch (const tfs::Error&) {
    }
    return 0;
}
