#include "tfs/selection/intelligent_scissors.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/segmentation.hpp>

#include "cv_bridge.h"
#include "tfs/core/error.h"

namespace tfs {

using namespace selection_detail;

namespace {

// OpenCV's sample settings: Canny edges (better than zero crossings on colour images) and a
// gradient cap so that one strong edge does not make every weaker one look free.
constexpr double kCannyLow = 32.0, kCannyHigh = 100.0;
constexpr float kGradientCap = 200.0f;

}  // namespace

struct IntelligentScissors::Impl {
    int width = 0, height = 0;
    cv::segmentation::IntelligentScissorsMB tool;
    std::vector<PixelPoint> anchors;
    std::vector<PixelPoint> path;

    void check(PixelPoint p) const {
        if (p.x < 0 || p.y < 0 || p.x >= width || p.y >= height)
            throw InputError("point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                             ") lies outside the " + sizeText(width, height) + " image");
    }
    /// The snapped path from the anchor the current map was built from to p, anchor first.
    std::vector<PixelPoint> contourTo(PixelPoint p) const {
        std::vector<cv::Point> c;
        tool.getContour(cv::Point(p.x, p.y), c, /*backward=*/false);
        std::vector<PixelPoint> out;
        out.reserve(c.size());
        for (const auto& q : c) out.push_back({q.x, q.y});
        return out;
    }
};

IntelligentScissors::IntelligentScissors(const Image& image) : impl_(std::make_unique<Impl>()) {
    if (image.empty()) throw InputError("intelligent scissors need a non-empty image");
    impl_->width = image.width;
    impl_->height = image.height;
    impl_->tool.setEdgeFeatureCannyParameters(kCannyLow, kCannyHigh);
    impl_->tool.setGradientMagnitudeMaxLimit(kGradientCap);
    impl_->tool.applyImage(toBgr(image));
}

IntelligentScissors::~IntelligentScissors() = default;
IntelligentScissors::IntelligentScissors(IntelligentScissors&&) noexcept = default;
IntelligentScissors& IntelligentScissors::operator=(IntelligentScissors&&) noexcept = default;

void IntelligentScissors::addPoint(PixelPoint p) {
    Impl& s = *impl_;
    s.check(p);
    if (!s.anchors.empty()) {
        auto segment = s.contourTo(p);
        // The segment starts at the previous anchor, already the path's last point.
        s.path.insert(s.path.end(), segment.begin() + (s.path.empty() ? 0 : 1), segment.end());
    } else {
        s.path.push_back(p);
    }
    s.anchors.push_back(p);
    s.tool.buildMap(cv::Point(p.x, p.y));
}

std::vector<PixelPoint> IntelligentScissors::previewTo(PixelPoint p) const {
    impl_->check(p);
    if (impl_->anchors.empty()) return {};
    return impl_->contourTo(p);
}

const std::vector<PixelPoint>& IntelligentScissors::path() const { return impl_->path; }
std::size_t IntelligentScissors::pointCount() const { return impl_->anchors.size(); }

Mask IntelligentScissors::closedMask() const {
    const Impl& s = *impl_;
    if (s.anchors.size() < 2)
        throw InputError("intelligent scissors need at least 2 points, got " +
                         std::to_string(s.anchors.size()));
    // The map is from the last anchor, so closing costs no new map.
    std::vector<PixelPoint> closing = impl_->contourTo(s.anchors.front());
    std::vector<cv::Point> polygon;
    polygon.reserve(s.path.size() + closing.size());
    for (const auto& p : s.path) polygon.emplace_back(p.x, p.y);
    for (std::size_t i = 1; i + 1 < closing.size(); ++i)
        polygon.emplace_back(closing[i].x, closing[i].y);
    Mask mask(s.width, s.height);
    cv::Mat canvas = view(mask);
    const std::vector<std::vector<cv::Point>> polygons{polygon};
    cv::fillPoly(canvas, polygons, cv::Scalar(255));
    cv::polylines(canvas, polygons, /*isClosed=*/true, cv::Scalar(255));
    return mask;
}

void IntelligentScissors::clear() {
    impl_->anchors.clear();
    impl_->path.clear();
}

Mask scissorsMask(const Image& image, const std::vector<PixelPoint>& points) {
    if (points.size() < 2)
        throw InputError("intelligent scissors need at least 2 points, got " +
                         std::to_string(points.size()));
    IntelligentScissors tool(image);
    for (const auto& p : points) tool.addPoint(p);
    return tool.closedMask();
}

}  // namespace tfs
