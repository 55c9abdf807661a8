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

// Headers that were read as something else without a word (issue 17: exit 0 on invalid input).
TEST(HostileNrrd, PerAxisFieldsMustListEveryAxisAndBeFinite) {
    const auto dir = test::scratchDir();
    const auto data = test::encode(std::vector<float>(27, 100.0f), ScalarType::Float32);
    const auto withField = [&](const std::string& name, const std::string& field) {
        test::writeFile(dir / name,
                        test::nrrdHeader({"type: float", "dimension: 3", "sizes: 3 3 3",
                                          "encoding: raw", "endian: little", field}) +
                            "\n",
                        data);
        return dir / name;
    };
    test::expectInputError(withField("inf.nrrd", "spacings: inf 1 1"), "'inf' is not a finite");
    test::expectInputError(withField("huge.nrrd", "spacings: 1e999 1 1"), "not a finite");
    test::expectInputError(withField("two.nrrd", "spacings: 1 1"),
                           "lists 2 values for dimension 3");
    test::expectInputError(withField("dirs.nrrd", "space directions: (1,0,0) (0,1,0)"),
                           "lists 2 entries for dimension 3");
    test::expectInputError(withField("dir2.nrrd", "space directions: (1,0) (0,1) (0,0)"),
                           "3 components");
    test::expectInputError(withField("origin.nrrd", "space origin: (1,2)"),
                           "one vector of 3 numbers");
    // "nan" is the spec's unknown spacing: it loads, at 1 mm.
    EXPECT_DOUBLE_EQ(loadVolume(withField("nan.nrrd", "spacings: nan 2 2")).spacing[0], 1.0);
}

TEST(HostileNrrd, GzipDataCutShortIsRefusedEvenWhenEveryVoxelIsThere) {
    // Deflate ends before its 8-byte trailer (CRC and length): the voxels may all be there,
    // but nothing vouches for them.
    const auto dir = test::scratchDir();
    const auto data = test::encode(std::vector<float>(27, 100.0f), ScalarType::Float32);
    const std::vector<unsigned char> gz = test::gzip(data);
    const std::string header = test::nrrdHeader({"type: float", "dimension: 3", "sizes: 3 3 3",
                                                 "encoding: gzip", "endian: little"}) +
                               "\n";
    test::writeFile(dir / "whole.nrrd", header, gz);
    EXPECT_EQ(loadVolume(dir / "whole.nrrd").data.size(), 27u);
    for (std::size_t cut : {1, 4, 8}) {
        const std::vector<unsigned char> shorter(gz.begin(), gz.end() - static_cast<long>(cut));
        const auto path = dir / ("cut" + std::to_string(cut) + ".nrrd");
        test::writeFile(path, header, shorter);
        test::expectInputError(path, "cut short");
    }
}

TEST(HostileMetaImage, NDimsDimSizeAndHeaderSizeMustAgree) {
    const auto dir = test::scratchDir();
    const auto data = test::encode(std::vector<float>(27, 100.0f), ScalarType::Float32);
    const auto mhd = [&](const std::string& name, const std::string& lines) {
        test::writeFile(
            dir / name,
            "ObjectType = Image\n" + lines + "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n",
            data);
        return dir / name;
    };
    EXPECT_EQ(loadVolume(mhd("ok.mhd", "NDims = 3\nDimSize = 3 3 3\n")).dims[2], 3);
    test::expectInputError(mhd("nd2.mhd", "NDims = 2\nDimSize = 3 3 3\n"), "for NDims 2");
    test::expectInputError(mhd("nd4.mhd", "NDims = 4\nDimSize = 3 3 3\n"), "for NDims 4");
    test::expectInputError(mhd("ndabc.mhd", "NDims = abc\nDimSize = 3 3 3\n"), "NDims");
    test::expectInputError(mhd("none.mhd", "DimSize = 3 3 3\n"), "lacks NDims");
    test::expectInputError(mhd("big.mhd", "NDims = 3\nDimSize = 3 3 1e20\n"), "DimSize");
    test::expectInputError(mhd("hs.mhd", "NDims = 3\nDimSize = 3 3 3\nHeaderSize = -5\n"),
                           "HeaderSize");
    test::expectInputError(mhd("sp.mhd", "NDims = 3\nDimSize = 3 3 3\nElementSpacing = 1 1\n"),
                           "ElementSpacing");
}

TEST(HostileNifti, ANonFiniteFrameInUseIsRefused) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::int16_t sform = 1;
    const auto path = niftiWith("srow.nii", 254, &sform, 2);
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(280);
    f.write(reinterpret_cast<const char*>(&nan), 4);
    f.close();
    test::expectInputError(path, "sform");
}

TEST(HostileNifti, DeclaredVoxelsBeyondTheFileAreRefusedBeforeVtkAllocates) {
    // Found by the fuzzer: a few hundred bytes declaring gigabytes of voxels made VTK allocate.
    const std::int16_t dims[3] = {1000, 1000, 1000};
    test::expectInputError(niftiWith("huge.nii", 42, dims, sizeof dims), "declares");
}

}  // namespace
}  // namespace tfs
