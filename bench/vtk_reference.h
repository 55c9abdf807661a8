#pragma once
// VTK's CPU volume mapper (vtkFixedPointVolumeRayCastMapper) set up like tfstudio's renderer:
// the reference the render benchmark times against. No VTK type leaks out of this header.
#include <memory>

#include "tfs/core/camera.h"
#include "tfs/core/image.h"
#include "tfs/core/volume.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/transfer_function.h"

namespace tfs::bench {

class VtkReference {
  public:
    /// Same view (camera frame from tfs::makeFrame), image size, sample distance, opacity unit
    /// distance, Phong terms and clipping (crop box as VTK's cropping region, planes as its
    /// clipping planes) as `settings`. Throws Error when there is no X display (this
    /// VTK build has no EGL/OSMesa: run under xvfb-run) or VTK cannot open a window.
    VtkReference(const Volume& volume, const Camera& camera, const RenderSettings& settings);
    ~VtkReference();
    VtkReference(const VtkReference&) = delete;
    VtkReference& operator=(const VtkReference&) = delete;

    /// Replaces the colour and opacity functions' points with the TF's.
    void setTransferFunction(const TransferFunction1D& tf);
    /// Render() and read the pixels back: an image in memory, as the other paths produce.
    [[nodiscard]] Image render();
    /// The mapper's worker-thread count.
    [[nodiscard]] int threads() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace tfs::bench
