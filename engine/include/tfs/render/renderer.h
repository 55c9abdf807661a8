#pragma once
// The CPU ray caster: trilinear sampling at a fixed number of samples per voxel, opacity
// correction for the step, gradient-based Phong shading with a headlight, front-to-back
// compositing with early ray termination, multithreaded over tiles.
#include <memory>

#include "tfs/core/camera.h"
#include "tfs/core/image.h"
#include "tfs/core/volume.h"
#include "tfs/core/voxel_layout.h"
#include "tfs/render/clipping.h"
#include "tfs/tf/lut.h"

namespace tfs {

struct Shading {
    bool enabled = true;
    float ambient = 0.25f;
    float diffuse = 0.65f;
    float specular = 0.25f;
    float specularPower = 24.0f;
    friend bool operator==(const Shading&, const Shading&) = default;
};

struct RenderSettings {
    int width = 256;
    int height = 256;
    double samplesPerVoxel = 2.0;  ///< step = smallest spacing / samplesPerVoxel
    /// The distance the TF's opacities are given for (mm); 0 = the smallest spacing, i.e. TF
    /// opacity is per voxel. Opacity is corrected to the step: 1 - (1 - a)^(step / unit).
    double opacityUnitDistance = 0.0;
    Rgb background{0.0f, 0.0f, 0.0f};
    Shading shading;
    float earlyTermination = 0.99f;  ///< stop a ray once its opacity reaches this
    int threads = 0;                 ///< 0 = all hardware threads
    int valueBins = 4096;            ///< classification grid along data values (at most
                                     ///< 65536 / gradientBins: 1024 for 2D TFs by default)
    int gradientBins = 64;           ///< along gradient magnitude (2D TFs), 2..256
    /// Crop box and clip planes (world mm) and the cap option: part of the view, applied by
    /// every path (direct, RayCache, visibility). Checked with validate(clipping, volume).
    Clipping clipping;
    /// Step over blocks of the volume the TF leaves transparent (direct path) or the support
    /// leaves out (RayCache build). Off is the reference that visits every sample; both give
    /// the same image and the same cache.
    bool skipEmptySpace = true;
    friend bool operator==(const RenderSettings&, const RenderSettings&) = default;
};

/// A volume made ready for rendering: each voxel's gradient (VoxelLayout), the ranges the
/// classification grid spans and a min-max block grid for empty-space skipping. Build once,
/// render often. Memory per voxel: the volume itself (4 bytes, float) and 16 bytes (exact) or
/// 8 (compact); moving the volume in (std::move) avoids a second copy of the first.
class PreparedVolume {
  public:
    /// Throws InputError when the volume fails validate().
    explicit PreparedVolume(Volume volume, VoxelLayout layout = VoxelLayout::automatic);
    ~PreparedVolume();
    PreparedVolume(PreparedVolume&&) noexcept;
    PreparedVolume& operator=(PreparedVolume&&) noexcept;

    [[nodiscard]] const Volume& volume() const;
    [[nodiscard]] float valueMin() const;
    [[nodiscard]] float valueMax() const;
    /// The 99.5th percentile of gradient magnitude: the top of the 2D TF's gradient axis.
    [[nodiscard]] float gradientMax() const;
    /// exact or compact (never automatic).
    [[nodiscard]] VoxelLayout layout() const;
    /// The classification grid for these settings.
    [[nodiscard]] LutDomain lutDomain(const RenderSettings& settings, bool twoD) const;

    struct Impl;
    [[nodiscard]] const Impl& impl() const { return *impl_; }

  private:
    std::unique_ptr<Impl> impl_;
};

/// The direct path: samples the volume along every ray. Throws InputError on a bad camera or
/// image size (width/height < 1 or > 16384), or clipping that validate() rejects.
Image render(const PreparedVolume& volume, const Lut& lut, const Camera& camera,
             const RenderSettings& settings);

struct VisibilityAttribution;
struct VisibleWeights;

/// As above, also filling `visible` with what each source of `attribution` puts on screen
/// (visibility.h). Throws as above, and Error when the attribution is for another domain.
Image render(const PreparedVolume& volume, const Lut& lut, const Camera& camera,
             const RenderSettings& settings, const VisibilityAttribution& attribution,
             VisibleWeights& visible);

/// Convenience: builds the LUT on the volume's domain and renders.
Image render(const PreparedVolume& volume, const TransferFunction& tf, const Camera& camera,
             const RenderSettings& settings);

}  // namespace tfs
