#pragma once
// The timeline's document: keyframes (with thumbnails), the segments between them and the
// tweened frames. It becomes a timeline::Animation for the project file and the tweener.
#include <QImage>
#include <QObject>
#include <vector>

#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::gui {

class StudioModel;

class TimelineModel : public QObject {
    Q_OBJECT
  public:
    explicit TimelineModel(QObject* parent = nullptr);

    [[nodiscard]] const std::vector<timeline::Keyframe>& keyframes() const { return keys_; }
    [[nodiscard]] const std::vector<timeline::Segment>& segments() const { return segments_; }
    [[nodiscard]] const std::vector<QImage>& thumbnails() const { return thumbs_; }
    void addKeyframe(const TransferFunction& tf, const QString& label);
    void removeKeyframe(int index);
    void setSegment(int index, const timeline::Segment& segment);
    /// Seconds keyframe `index` stays on screen beyond its frame (>= 0).
    void setHold(int index, double seconds);
    void setThumbnail(int index, const QImage& image);

    /// Frame size (square) and rate of the tweens and of the project.
    int frameSize = 128;
    double fps = 30.0;
    /// Focus keyframe and distortion of the fisheye time warp; distortion 0 = off.
    int fisheyeFocus = 0;
    double fisheyeDistortion = 0.0;

    /// The animation of these keyframes seen through the studio's volume and camera.
    /// Throws InputError (through timeline::validate) when it is not a valid animation.
    [[nodiscard]] timeline::Animation toAnimation(const StudioModel& studio) const;
    /// Takes a loaded project's keyframes, segments, size and rate (thumbnails are re-made).
    void setFromAnimation(const timeline::Animation& animation);

    [[nodiscard]] const std::vector<timeline::Frame>& frames() const { return frames_; }
    [[nodiscard]] const std::vector<QImage>& frameImages() const { return frameImages_; }
    /// Seconds each frame stays on screen: 1 / fps, plus the keyframe holds, warped by the
    /// fisheye when it is on.
    [[nodiscard]] std::vector<double> displayDurations() const;
    void setFrames(std::vector<timeline::Frame> frames);

  signals:
    void keyframesChanged();
    void thumbnailChanged(int index);
    void framesChanged();
    void durationsChanged();  ///< a hold or the fisheye changed

  private:
    std::vector<timeline::Keyframe> keys_;
    std::vector<timeline::Segment> segments_;
    std::vector<QImage> thumbs_;
    std::vector<timeline::Frame> frames_;
    std::vector<QImage> frameImages_;
};

}  // namespace tfs::gui
