#include "timeline_model.h"

#include <algorithm>

#include "qt_image.h"
#include "studio_model.h"
#include "tfs/timeline/durations.h"

namespace tfs::gui {

TimelineModel::TimelineModel(QObject* parent) : QObject(parent) {}

void TimelineModel::bump() {
    ++revision_;
    emit revisionChanged();
}

void TimelineModel::addKeyframe(const TransferFunction& tf, const QString& label) {
    timeline::Keyframe key;
    key.tf = tf;
    key.label = label.toStdString();
    keys_.push_back(std::move(key));
    thumbs_.emplace_back();
    // Linear by default: it answers at once; similarity is one click away per segment.
    if (keys_.size() > 1) segments_.push_back({timeline::TweenMethod::Linear, 10});
    keyframeSerial_ = ++serials_;
    bump();
    emit keyframesChanged();
}

RemovedKeyframe TimelineModel::removeKeyframe(int index) {
    RemovedKeyframe removed;
    if (index < 0 || index >= int(keys_.size())) return removed;
    removed.index = index;
    removed.key = keys_[index];
    removed.thumbnail = thumbs_[index];
    removed.fisheyeFocus = fisheyeFocus_;
    removed.lod = lod_;
    removed.frames = sequence_.frames;
    keys_.erase(keys_.begin() + index);
    thumbs_.erase(thumbs_.begin() + index);
    // The last keyframe takes the segment into it, any other the one out of it: the segment
    // into a middle keyframe then leads to the keyframe after it.
    if (!segments_.empty()) {
        removed.segmentIndex = std::min<int>(index, int(segments_.size()) - 1);
        removed.segment = segments_[removed.segmentIndex];
        segments_.erase(segments_.begin() + removed.segmentIndex);
    }
    if (fisheyeFocus_ > index || fisheyeFocus_ >= int(keys_.size()))
        fisheyeFocus_ = std::max(0, fisheyeFocus_ - 1);
    lod_.clear();  // its indices named the old keyframes
    keyframeSerial_ = ++serials_;
    bump();
    emit keyframesChanged();
    setFrames({});
    emit durationsChanged();
    return removed;
}

void TimelineModel::restoreKeyframe(const RemovedKeyframe& removed) {
    if (removed.index < 0 || removed.index > int(keys_.size())) return;
    keys_.insert(keys_.begin() + removed.index, removed.key);
    thumbs_.insert(thumbs_.begin() + removed.index, removed.thumbnail);
    if (removed.segmentIndex >= 0 && removed.segmentIndex <= int(segments_.size()))
        segments_.insert(segments_.begin() + removed.segmentIndex, removed.segment);
    fisheyeFocus_ = removed.fisheyeFocus;
    lod_ = removed.lod;
    keyframeSerial_ = ++serials_;
    bump();
    emit keyframesChanged();
    setFrames(removed.frames);
    emit durationsChanged();
}

void TimelineModel::setSegment(int index, const timeline::Segment& segment) {
    if (index < 0 || index >= int(segments_.size())) return;
    if (segments_[index] == segment) return;
    segments_[index] = segment;
    bump();
    emit segmentsChanged();
}

void TimelineModel::setSegments(const std::vector<timeline::Segment>& segments) {
    if (segments.size() != segments_.size() || segments == segments_) return;
    segments_ = segments;
    bump();
    emit segmentsChanged();
}

void TimelineModel::setSegmentFrames(const std::vector<int>& frames) {
    if (frames.size() != segments_.size()) return;
    std::vector<timeline::Segment> segments = segments_;
    for (std::size_t i = 0; i < frames.size(); ++i) segments[i].frames = frames[i];
    setSegments(segments);
}

std::vector<double> TimelineModel::segmentStarts() const {
    std::vector<double> starts = keyTimes();
    for (std::size_t k = 0; k < starts.size() && k < keys_.size(); ++k) starts[k] += keys_[k].hold;
    return starts;
}

void TimelineModel::setHold(int index, double seconds) {
    if (index < 0 || index >= int(keys_.size())) return;
    keys_[index].hold = std::max(0.0, seconds);
    bump();
    emit durationsChanged();
}

void TimelineModel::setThumbnail(int index, const QImage& image) {
    if (index < 0 || index >= int(thumbs_.size())) return;
    thumbs_[index] = image;
    emit thumbnailChanged(index);
}

void TimelineModel::setFrameSize(int pixels) {
    if (pixels == frameSize_) return;
    frameSize_ = pixels;
    bump();
    emit settingsChanged();
}

void TimelineModel::setFps(double fps) {
    if (fps == fps_) return;
    fps_ = fps;
    bump();
    emit settingsChanged();
    emit durationsChanged();
}

void TimelineModel::setFisheye(int focus, double distortion) {
    // Without distortion the focus is only the selected keyframe: nothing the file holds.
    const bool effective =
        distortion != fisheyeDistortion_ || (focus != fisheyeFocus_ && distortion > 0);
    fisheyeFocus_ = focus;
    fisheyeDistortion_ = distortion;
    if (!effective) return;
    bump();
    emit durationsChanged();
}

void TimelineModel::setTracks(const timeline::Tracks& tracks) {
    tracks_ = tracks;
    bump();
    emit tracksChanged();
}

timeline::Animation TimelineModel::timing() const {
    // The times need only the rate, the frames and the holds: no copies of the TFs (the track
    // view asks at every paint).
    timeline::Animation a;
    a.fps = fps_;
    a.segments = segments_;
    a.keyframes.resize(keys_.size());
    for (std::size_t k = 0; k < keys_.size(); ++k) a.keyframes[k].hold = keys_[k].hold;
    return a;
}

std::vector<double> TimelineModel::keyTimes() const { return timeline::keyTimes(timing()); }

double TimelineModel::end() const { return timeline::animationEnd(timing()); }

timeline::SequenceOptions TimelineModel::tweenOptions(const StudioModel& studio) {
    timeline::SequenceOptions options;
    const EditSettings& edit = studio.editSettings();
    options.tween.optimizer.maxGenerations =
        std::min(edit.generations, options.tween.optimizer.maxGenerations);
    options.tween.optimizer.population = edit.population;
    return options;
}

timeline::Animation TimelineModel::toAnimation(const StudioModel& studio) const {
    timeline::Animation a;
    a.volume = studio.volumePath().toStdString();
    a.camera = studio.camera();
    a.width = a.height = frameSize_;
    a.fps = fps_;
    a.keyframes = keys_;
    a.segments = segments_;
    a.lod = lod_;
    if (fisheyeDistortion_ > 0) a.fisheye = timeline::Fisheye{fisheyeFocus_, fisheyeDistortion_};
    // Track keys past a shortened timeline's end stay here, out of the animation.
    const double end = timeline::animationEnd(a) + 1e-9;
    auto within = [end](const auto& keys) {
        auto kept = keys;
        kept.erase(
            std::remove_if(kept.begin(), kept.end(), [end](const auto& k) { return k.time > end; }),
            kept.end());
        return kept;
    };
    a.tracks.camera = within(tracks_.camera);
    a.tracks.clipping = within(tracks_.clipping);
    // The studio's own clipping, while none is keyed, cuts the whole animation like the view:
    // one key at 0, which the project keeps (MainWindow::openProject takes it back).
    if (a.tracks.clipping.empty() && studio.clipping().active())
        a.tracks.clipping.push_back({0.0, studio.clipping(), {}});
    a.tracks.captions = within(tracks_.captions);
    // Named views ("view": "left") of keyframes and camera keys take their angles from the
    // volume's patient frame, as the CLI resolves them when it loads a project.
    if (studio.volume()) (void)timeline::resolveNamedViews(a, studio.volume()->volume());
    timeline::validate(a, "timeline");
    return a;
}

void TimelineModel::setFromAnimation(const timeline::Animation& animation) {
    keys_ = animation.keyframes;
    segments_ = animation.segments;
    lod_ = animation.lod;
    tracks_ = animation.tracks;
    thumbs_.assign(keys_.size(), QImage());
    frameSize_ = animation.width;
    fps_ = animation.fps;
    fisheyeFocus_ = animation.fisheye ? animation.fisheye->focus : 0;
    fisheyeDistortion_ = animation.fisheye ? animation.fisheye->distortion : 0.0;
    keyframeSerial_ = ++serials_;
    bump();
    setFrames({});
    emit keyframesChanged();
    emit settingsChanged();
    emit durationsChanged();
    emit tracksChanged();
}

std::vector<double> TimelineModel::displayDurations() const {
    if (sequence_.frames.empty()) return {};
    timeline::Animation a;
    a.fps = fps_;
    a.keyframes = keys_;
    if (fisheyeDistortion_ > 0) a.fisheye = timeline::Fisheye{fisheyeFocus_, fisheyeDistortion_};
    try {
        return timeline::frameDurations(a, sequence_);
    } catch (const std::exception&) {
        a.fisheye.reset();  // a warp the library refuses: the frames keep their own time
        return timeline::frameDurations(a, sequence_);
    }
}

void TimelineModel::setFrames(std::vector<timeline::Frame> frames) {
    sequence_.frames = std::move(frames);
    frameImages_.clear();
    for (const timeline::Frame& f : sequence_.frames) frameImages_.push_back(toQImage(f.image));
    emit framesChanged();
}

}  // namespace tfs::gui
