#pragma once
// Intelligent scissors (Mortensen & Barrett 1995, paper 4.1) through OpenCV's
// IntelligentScissorsMB: the user clicks points along a feature's outline, the path between
// consecutive points follows the cheapest route along edges, and the closed contour becomes a
// filled mask. A click costs one shortest-path map from the new point (about 0.1 s at 512 px);
// the preview while the mouse moves is a walk back along that map (microseconds).
#include <memory>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/selection/masks.h"

namespace tfs {

class IntelligentScissors {
  public:
    /// Extracts the edge features (Canny) of the image. Throws InputError when it is empty.
    explicit IntelligentScissors(const Image& image);
    ~IntelligentScissors();
    IntelligentScissors(IntelligentScissors&&) noexcept;
    IntelligentScissors& operator=(IntelligentScissors&&) noexcept;

    /// Fixes the path from the last point to `p` and makes `p` the new anchor.
    /// Throws InputError when p lies outside the image.
    void addPoint(PixelPoint p);
    /// The path the next click would add: from the last anchor to p (empty before the first
    /// point). Throws InputError when p lies outside the image.
    [[nodiscard]] std::vector<PixelPoint> previewTo(PixelPoint p) const;
    /// The fixed path so far, first anchor to last.
    [[nodiscard]] const std::vector<PixelPoint>& path() const;
    [[nodiscard]] std::size_t pointCount() const;
    /// Closes the path back to the first point (snapped too) and fills it: 255 inside and on
    /// the contour. Throws InputError with fewer than 2 points.
    [[nodiscard]] Mask closedMask() const;
    /// Drops the points (the image's features stay).
    void clear();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// One shot: the filled contour through the points, in order, closed back to the first.
/// Throws InputError with fewer than 2 points or a point outside the image.
Mask scissorsMask(const Image& image, const std::vector<PixelPoint>& points);

}  // namespace tfs
