#pragma once
// The fast path for many renders with one camera and a changing TF (the optimizer's case): every
// ray's samples are cached once as (classification-grid index, shading terms); samples that no
// candidate TF can make visible are dropped; each new TF then costs lookups and compositing only.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "tfs/render/renderer.h"

namespace tfs {

class RayCache {
  public:
    /// Casts every ray once. `support` (optional, one flag per classification-grid cell of
    /// `domain`) marks the cells any future TF may give non-zero opacity; samples in other cells
    /// are dropped. Without it, cells are kept unless the value lies outside the domain.
    /// Throws InputError on a bad camera or size.
    RayCache(const PreparedVolume& volume, const Camera& camera, const RenderSettings& settings,
             const LutDomain& domain, const std::vector<std::uint8_t>* support = nullptr);
    ~RayCache();
    RayCache(RayCache&&) noexcept;
    RayCache& operator=(RayCache&&) noexcept;

    /// Renders with a LUT on the cache's domain (throws Error when the domain differs).
    /// `threads` = 0 uses the settings' thread count; 1 renders on the calling thread (what
    /// parallel callers such as the optimizer want).
    [[nodiscard]] Image render(const Lut& lut, int threads = 0) const;
    /// As above, also filling `visible` with what each source of `attribution` puts on screen
    /// (visibility.h; on every second pixel in x and y from 128 x 128 up, see
    /// VisibleWeights::step); `attribution` must be on the cache's domain (throws Error
    /// otherwise) and have at most kMaxVisibilitySources sources.
    [[nodiscard]] Image render(const Lut& lut, int threads,
                               const VisibilityAttribution& attribution,
                               VisibleWeights& visible) const;
    static constexpr int kMaxVisibilitySources = 8;
    /// Renders several LUTs, each as render(*luts[i], threads, attribution, visible[i]) would, bit
    /// for bit, but several in one pass over the cache: a translucent candidate streams the
    /// whole cache, which costs more than compositing it. A pass takes up to kBatch LUTs with
    /// AVX-512, 8 with AVX2, 4 otherwise, fewer on a large grid (one for a 2D TF's default
    /// 65,536 cells, whose interleaved table would leave the cache), and at most `maxLanes`
    /// (1, 4, 8 or 16: the tests compare the widths). An attribution with sources > 0 asks for
    /// `visible` (resized to one per LUT). Throws Error as render, and for visibility asked for
    /// without `visible`.
    [[nodiscard]] std::vector<Image> renderBatch(std::span<const Lut* const> luts, int threads,
                                                 const VisibilityAttribution& attribution,
                                                 std::vector<VisibleWeights>* visible,
                                                 int maxLanes = kBatch) const;
    static constexpr int kBatch = 16;
    /// Builds the LUT from a TF on the cache's domain, then renders.
    [[nodiscard]] Image render(const TransferFunction& tf, int threads = 0) const;

    [[nodiscard]] const LutDomain& domain() const;
    [[nodiscard]] std::size_t sampleCount() const;  ///< samples kept
    [[nodiscard]] std::size_t bytes() const;        ///< memory held

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The ray caches of recent views, so that a run of edits from one view (a tween segment's
/// in-betweens) casts its rays once instead of once an edit. A cache is shared only for the same
/// volume object, camera, settings, domain and support. Not thread-safe: one store per run of
/// edits, used while its volume lives.
class RayCacheStore {
  public:
    explicit RayCacheStore(std::size_t capacity = 2);
    ~RayCacheStore();
    RayCacheStore(const RayCacheStore&) = delete;
    RayCacheStore& operator=(const RayCacheStore&) = delete;

    /// The kept cache for these arguments, or a new one (kept, the oldest given up beyond the
    /// capacity). Throws as the RayCache constructor.
    std::shared_ptr<const RayCache> get(const PreparedVolume& volume, const Camera& camera,
                                        const RenderSettings& settings, const LutDomain& domain,
                                        const std::vector<std::uint8_t>* support);
    [[nodiscard]] long builds() const { return builds_; }  ///< caches built so far

  private:
    struct Entry;
    std::size_t capacity_;
    std::vector<Entry> entries_;  // most recent last
    long builds_ = 0;
};

/// The support of a set of TFs on a domain: a cell is set when any TF has opacity > 0 there.
std::vector<std::uint8_t> opacitySupport(const std::vector<Lut>& luts);

}  // namespace tfs
