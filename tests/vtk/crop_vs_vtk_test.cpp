// The crop box against VTK's cropping region (vtkFixedPointVolumeRayCastMapper, sub-volume) on
// the sample CT head, unshaded (where the two renderers agree, docs/benchmarks.md): the same
// image within tolerance, and the crop visibly changes it.
#include <gtest/gtest.h>

#include <cstdio>

#include "test_paths.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/tf_io.h"
#include "vtk_reference.h"

namespace tfs {
namespace {

// Pixels lit (channel sum > 30) in one image and not in the other.
double silhouetteMismatch(const Image& a, const Image& b) {
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const auto* p = a.pixel(x, y);
            const auto* q = b.pixel(x, y);
            n += (p[0] + p[1] + p[2] > 30) != (q[0] + q[1] + q[2] > 30);
        }
    return double(n) / (a.width * a.height);
}

TEST(CropVsVtk, CropBoxMatchesVtksCroppingRegionOnTheSampleCt) {
    const auto ct = test::sourceDir() / "samples" / "data" / "ct-head.nhdr";
    if (!std::filesystem::exists(ct)) GTEST_SKIP() << "no sample data (./tfs.sh samples)";
    const Volume volume = loadVolume(ct);
    const auto tf = std::get<TransferFunction1D>(
        loadTransferFunction(test::sourceDir() / "samples" / "tf" / "ct-skin.json"));
    Camera camera;
    camera.azimuth = 30;
    camera.elevation = 20;
    RenderSettings s;
    s.width = s.height = 128;
    s.shading.enabled = false;
    s.threads = 2;
    RenderSettings cropped = s;
    // The head spans 0..244 x 0..244 x 0..160.5 mm: keep a block that cuts the face and the
    // top of the skull.
    cropped.clipping.box = CropBox{{40, 200, 30, 170, 10, 120}};

    const PreparedVolume prepared(volume);
    const Image ours = render(prepared, tf, camera, cropped);
    const Image oursFull = render(prepared, tf, camera, s);
    bench::VtkReference vtk(volume, camera, cropped);
    vtk.setTransferFunction(tf);
    const Image theirs = vtk.render();
    bench::VtkReference vtkFull(volume, camera, s);
    vtkFull.setTransferFunction(tf);
    const Image theirsFull = vtkFull.render();

    const auto d = compareImages(ours, theirs);
    const auto full = compareImages(oursFull, theirsFull);
    // Unclipped, the two renderers differ by ~1.3 grey levels; the crop must not add more
    // than 1.5 to that, and the silhouettes agree on all but 2 % of the pixels.
    EXPECT_LT(d.meanAbs, full.meanAbs + 1.5) << "uncropped " << full.meanAbs;
    EXPECT_LT(silhouetteMismatch(ours, theirs), 0.02);
    // The crop did something, in both.
    EXPECT_GT(compareImages(ours, oursFull).meanAbs, 5.0);
    EXPECT_GT(compareImages(theirs, theirsFull).meanAbs, 5.0);
    std::printf("cropped: mean %.2f max %d, mismatch %.4f; uncropped mean %.2f\n", d.meanAbs,
                d.maxAbs, silhouetteMismatch(ours, theirs), full.meanAbs);
    // Both images stay in the test's scratch folder for a look.
    const auto dir = test::scratchDir();
    writePng(dir / "ours.png", ours);
    writePng(dir / "vtk.png", theirs);
}

}  // namespace
}  // namespace tfs
