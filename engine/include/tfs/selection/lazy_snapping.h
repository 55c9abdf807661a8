#pragma once
// Lazy snapping (Li et al. 2004, paper 4.1): the user paints strokes inside (foreground) and
// outside (background) a feature; a graph cut snaps the mask to the feature's boundary. Here the
// cut is OpenCV's GrabCut (colour GMMs + min-cut), initialised from the strokes: painted pixels
// are hard constraints, the rest starts as "probably foreground" where its colour lies nearer a
// foreground stroke colour than any background one (Li et al.'s likelihood energy), else
// "probably background". The object keeps the GMMs and the label map between updates, so more
// strokes refine the previous result with one GrabCut iteration instead of starting over.
#include <memory>

#include "tfs/core/image.h"

namespace tfs {

struct LazySnappingOptions {
    int initialIterations = 2;  ///< GrabCut iterations on the first update
    int updateIterations = 1;   ///< on every later update
    int colourClusters = 8;     ///< k-means clusters per stroke set for the initial labels
};

class LazySnapping {
  public:
    /// Throws InputError when the image is empty.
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
    /// Forgets all strokes and the colour models.
    void reset();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// One shot: the selection from one set of strokes. Throws InputError as update() does.
Mask lazySnap(const Image& image, const Mask& foreground, const Mask& background,
              const LazySnappingOptions& options = {});

}  // namespace tfs
