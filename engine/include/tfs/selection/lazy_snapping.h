#pragma once
// Lazy snapping (Li et al. 2004, paper 4.1): the user paints strokes inside (foreground) and
// outside (background) a feature; a graph cut snaps the mask to the feature's boundary. As in Li
// et al., the image is first over-segmented into small watershed regions whose borders follow
// its edges (once per image); each update then cuts the region graph: a region costs the
// distance of its mean colour to the nearest foreground stroke colour relative to the nearest
// background one (k-means clusters of the painted regions' colours), painted regions are fixed, and
// neighbouring regions of similar colour prefer the same label. The graph has a few thousand
// nodes instead of a node per pixel, so an update costs milliseconds; the mask's edges are the
// regions' borders.
#include <memory>

#include "tfs/core/image.h"

namespace tfs {

struct LazySnappingOptions {
    int regionSize = 6;       ///< watershed seeds one per regionSize x regionSize pixels
    int colourClusters = 8;   ///< k-means clusters of each side's stroke colours
    double smoothness = 2.0;  ///< weight of a border pixel against a region pixel's colour cost
};

class LazySnapping {
  public:
    /// Over-segments the image (about 0.1 s at 512 px). Throws InputError when the image is empty
    /// or an option is out of range (regionSize, colourClusters < 1, smoothness < 0).
    explicit LazySnapping(const Image& image, const LazySnappingOptions& options = {});
    ~LazySnapping();
    LazySnapping(LazySnapping&&) noexcept;
    LazySnapping& operator=(LazySnapping&&) noexcept;

    /// Adds strokes (non-zero pixels; either mask may be empty() to add none) and recomputes the
    /// selection. A pixel painted in both counts as foreground; a later stroke overrides an
    /// earlier one. Returns the selection (0/255, the image's size).
    /// Throws InputError when a stroke mask's size differs from the image's, or when, after this
    /// call, no foreground or no background pixel has been painted (nothing is changed then).
    const Mask& update(const Mask& foreground, const Mask& background);

    /// The current selection (empty before the first successful update).
    [[nodiscard]] const Mask& mask() const;
    /// Forgets all strokes (the regions stay).
    void reset();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// One shot: the selection from one set of strokes. Throws InputError as update() does.
Mask lazySnap(const Image& image, const Mask& foreground, const Mask& background,
              const LazySnappingOptions& options = {});

}  // namespace tfs
