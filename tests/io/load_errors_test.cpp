#include <gtest/gtest.h>

#include "io_test_files.h"
#include "test_paths.h"
#include "tfs/io/volume_io.h"

namespace tfs {
namespace {

TEST(LoadErrors, MissingFileUnknownExtensionAndRawWithoutLayout) {
    const auto dir = test::scratchDir();
    test::expectInputError(dir / "absent.nrrd", "file not found");
    test::expectInputError(dir / "absent.nii.gz", "file not found");
    test::writeFile(dir / "scan.png", "", test::pngSignature());
    test::expectInputError(dir / "scan.png", "unknown extension '.png'");
    test::writeFile(dir / "volume.raw", std::string(64, '\0'));
    test::expectInputError(dir / "volume.raw", "needs a layout");
}

TEST(LoadErrors, ExtensionsAreCaseInsensitive) {
    const auto dir = test::scratchDir();
    test::writeFile(
        dir / "UPPER.NRRD",
        test::nrrdHeader({"type: uint8", "dimension: 3", "sizes: 2 2 2", "encoding: raw"}) + "\n",
        std::vector<unsigned char>(8, 9));
    const Volume v = loadVolume(dir / "UPPER.NRRD");
    EXPECT_EQ(v.dims, (std::array<int, 3>{2, 2, 2}));
    EXPECT_EQ(v.data, std::vector<float>(8, 9.0f));
}

}  // namespace
}  // namespace tfs
