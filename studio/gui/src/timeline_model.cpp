#include "timeline_model.h"

#include <algorithm>

#include "qt_image.h"
#include "studio_model.h"
#include "tfs/timeline/fisheye.h"

namespace tfs::gui {

TimelineModel::TimelineModel(QObject* parent) : QObject(parent) {}

void TimelineModel::addKeyframe(const TransferFunction& tf, const QString& label) {
    timeline::Keyframe key;
    key.tf = tf;
    key.label = label.toStdString();
    keys_.push_back(std::move(key));
    thumbs_.emplace_back();
    // Linear by default: it answers at once; similarity is one click away per segment.
    if (keys_.size() > 1) segments_.push_back({timeline::TweenMethod::Linear, 10});
    emit keyframesChanged();
}

void TimelineModel::removeKeyframe(int index) {
    if (index < 0 || index >= int(keys_.size())) return;
    keys_.erase(keys_.begin() + index);
    thumbs_.erase(thumbs_.begin() + index);
    if (!segments_.empty())
        segments_.erase(segments_.begin() + std::min<int>(index, int(segments_.size()) - 1));
    emit keyframesChanged();
}

void TimelineModel::setSegment(int index, const timeline::Segment& segment) {
    if (index < 0 || index >= int(segments_.size())) return;
    segments_[index] = segment;
}

void TimelineModel::setHold(int index, double seconds) {
    if (index < 0 || index >= int(keys_.size())) return;
    keys_[index].hold = std::max(0.0, seconds);
    emit durationsChanged();
}

void TimelineModel::setThumbnail(int index, const QImage& image) {
    if (index < 0 || index >= int(thumbs_.size())) return;
    thumbs_[index] = image;
    emit thumbnailChanged(index);
}

timeline::Animation TimelineModel::toAnimation(const StudioModel& studio) const {
    timeline::Animation a;
    a.volume = studio.volumePath().toStdString();
    a.camera = studio.camera();
    a.width = a.height = frameSize;
    a.fps = fps;
    a.keyframes = keys_;
    a.segments = segments_;
    if (fisheyeDistortion > 0) a.fisheye = timeline::Fisheye{fisheyeFocus, fisheyeDistortion};
    timeline::validate(a, "timeline");
    return a;
}

void TimelineModel::setFromAnimation(const timeline::Animation& animation) {
    keys_ = animation.keyframes;
    segments_ = animation.segments;
    thumbs_.assign(keys_.size(), QImage());
    frameSize = animation.width;
    fps = animation.fps;
    fisheyeFocus = animation.fisheye ? animation.fisheye->focus : 0;
    fisheyeDistortion = animation.fisheye ? animation.fisheye->distortion : 0.0;
    setFrames({});
    emit keyframesChanged();
}

std::vector<double> TimelineModel::displayDurations() const {
    std::vector<double> base, positions;
    for (std::size_t j = 0; j < frames_.size(); ++j) {
        const timeline::Frame& f = frames_[j];
        double d = 1.0 / fps;
        // A keyframe's hold comes from the keyframe it is: segment s step N is keyframe s + 1.
        if (f.keyframe) {
            const std::size_t k = f.step == 0 ? f.segment : f.segment + 1;
            if (k < keys_.size()) d += keys_[k].hold;
        }
        base.push_back(d);
        positions.push_back(f.segment + double(f.step) / std::max(1, f.steps));
    }
    if (fisheyeDistortion <= 0 || base.empty()) return base;
    double total = 0;
    for (double d : base) total += d;
    try {
        return timeline::fisheyeDurations(base, positions, fisheyeFocus, fisheyeDistortion, total);
    } catch (const std::exception&) {
        return base;
    }
}

void TimelineModel::setFrames(std::vector<timeline::Frame> frames) {
    frames_ = std::move(frames);
    frameImages_.clear();
    for (const timeline::Frame& f : frames_) frameImages_.push_back(toQImage(f.image));
    emit framesChanged();
}

}  // namespace tfs::gui
