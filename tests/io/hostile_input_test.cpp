// Inputs a hostile user tried (issue 17): each crashed, hung or allocated gigabytes before; each
// must now be a one-line InputError naming the file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <vtkNIFTIImageWriter.h>

#include <cstring>

#include "io_test_files.h"
#include "test_paths.h"
#include "tfs/io/volume_io.h"
#include "tfs/tf/tf_io.h"
#include "vtk_test_images.h"

namespace tfs {
namespace {

// A valid NIfTI-1 file of a small ramp, then one header field overwritten.
std::filesystem::path niftiWith(const std::string& name, std::size_t offset, const void* value,
                                std::size_t size) {
    const auto path = test::scratchDir() / name;
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(test::rampImage({4, 4, 4}, VTK_SHORT));
    writer->SetFileName(path.string().c_str());
    writer->Write();
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(offset));
    f.write(static_cast<const char*>(value), static_cast<std::streamsize>(size));
    return path;
}

TEST(HostileNifti, AnUnknownDatatypeIsRefusedBeforeVtkReadsIt) {
    const std::int16_t datatype = 9999;
    test::expectInputError(niftiWith("datatype.nii", 70, &datatype, 2), "datatype 9999");
}

TEST(HostileNifti, ZeroVoxelSizeInfiniteScaleAndBadMagicAreRefused) {
    const float zero = 0.0f, inf = std::numeric_limits<float>::infinity();
    test::expectInputError(niftiWith("pixdim.nii", 80, &zero, 4), "pixdim[1]");
    test::expectInputError(niftiWith("slope.nii", 112, &inf, 4), "scl_slope");
    test::expectInputError(niftiWith("magic.nii", 344, "xxxx", 4), "magic");
    const std::int16_t bitpix = 0;
    test::expectInputError(niftiWith("bitpix.nii", 72, &bitpix, 2), "bitpix 0");
    const std::int16_t dim0 = 0;
    test::expectInputError(niftiWith("dim0.nii", 40, &dim0, 2), "dim[0]");
}

TEST(HostileDicom, AFifoInTheFolderIsRefusedInsteadOfBlocking) {
    const auto dir = test::scratchDir() / "series";
    std::filesystem::create_directories(dir);
    test::writeFile(dir / "slice.dcm", "not really DICOM");
    ASSERT_EQ(mkfifo((dir / "pipe").c_str(), 0600), 0);
    test::expectInputError(dir, "pipe");
}

TEST(HostileNrrd, ADeclaredVolumeTooLargeForMemoryIsRefusedBeforeAllocating) {
    // 2 MB of noise claiming to be 2000 x 1000 x 1000 gzipped bytes: refused from the header,
    // before gigabytes are allocated and the noise inflated.
    const auto dir = test::scratchDir();
    std::vector<unsigned char> noise(1 << 21);
    for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<unsigned char>(i * 7919);
    test::writeFile(dir / "noise.gz", "", noise);
    test::writeFile(dir / "bomb.nhdr",
                    test::nrrdHeader({"type: uchar", "dimension: 3", "sizes: 200000 10000 10000",
                                      "encoding: gzip", "data file: noise.gz"}) +
                        "\n");
    test::expectInputError(dir / "bomb.nhdr", "in memory");
}

TEST(HostileNrrd, NonFiniteOriginAndAbsurdSpacingAreRefused) {
    const auto dir = test::scratchDir();
    const auto data = test::encode(std::vector<float>(27, 100.0f), ScalarType::Float32);
    test::writeFile(
        dir / "nan.nrrd",
        test::nrrdHeader({"type: float", "dimension: 3", "sizes: 3 3 3", "encoding: raw",
                          "endian: little", "space: 3D-right-anterior-superior",
                          "space directions: (1,0,0) (0,1,0) (0,0,1)", "space origin: (nan,0,0)"}) +
            "\n",
        data);
    test::expectInputError(dir / "nan.nrrd", "origin");
    test::writeFile(
        dir / "tiny.nrrd",
        test::nrrdHeader({"type: float", "dimension: 3", "sizes: 3 3 3", "encoding: raw",
                          "endian: little", "spacings: 1e-20 1e-20 1e-20"}) +
            "\n",
        data);
    test::expectInputError(dir / "tiny.nrrd", "spacing 1e-20");
}

TEST(HostileNrrd, AHeaderLineOfMegabytesIsNotReadIntoMemory) {
    // The magic, then 3 MB without a newline: refused after the first MiB.
    const auto path = test::scratchDir() / "nul.nhdr";
    test::writeFile(path, "NRRD0004\n", std::vector<unsigned char>(3 << 20, 0));
    test::expectInputError(path, "no blank line in the first 1 MiB");
}

TEST(HostileJson, ATransferFunctionFileOfGigabytesIsRefusedUnread) {
    // A sparse 100 MiB file: refused from its size, nothing read.
    const auto path = test::scratchDir() / "huge.json";
    test::writeFile(path, "[");
    std::filesystem::resize_file(path, 100u << 20);
    try {
        (void)loadTransferFunction(path);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("at most 64 MiB"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace tfs
