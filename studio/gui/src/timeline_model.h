#pragma once
// The timeline's document: keyframes (with thumbnails), the segments between them, the project's
// frame size, rate and fisheye, and the tweened frames. It becomes a timeline::Animation for the
// project file and the tweener.
#include <QImage>
#include <QObject>
#include <vector>

#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::gui {

class StudioModel;

/// What removeKeyframe took out, so that restoreKeyframe can put it back (undo).
struct RemovedKeyframe {
    int index = -1;
    timeline::Keyframe key;
    QImage thumbnail;
    int segmentIndex = -1;  ///< the segment dropped with it, -1 when there was none
    timeline::Segment segment;
    int fisheyeFocus = 0;
    std::vector<timeline::LodMerge> lod;
    std::vector<timeline::Frame> frames;  ///< the tweens, made for the keyframes before
};

class TimelineModel : public QObject {
    Q_OBJECT
  public:
    explicit TimelineModel(QObject* parent = nullptr);

    [[nodiscard]] const std::vector<timeline::Keyframe>& keyframes() const { return keys_; }
    [[nodiscard]] const std::vector<timeline::Segment>& segments() const { return segments_; }
    [[nodiscard]] const std::vector<QImage>& thumbnails() const { return thumbs_; }
    void addKeyframe(const TransferFunction& tf, const QString& label);
    /// Drops the keyframe, one of its segments and the tweened frames (they showed the old
    /// keyframes); returns what restoreKeyframe needs to undo it (index -1: nothing removed).
    RemovedKeyframe removeKeyframe(int index);
    void restoreKeyframe(const RemovedKeyframe& removed);
    void setSegment(int index, const timeline::Segment& segment);
    /// All segments at once (one change); ignored unless there are as many as now.
    void setSegments(const std::vector<timeline::Segment>& segments);
    /// The frame counts alone of all segments (one change; methods and easings stay);
    /// ignored unless there are as many as segments.
    void setSegmentFrames(const std::vector<int>& frames);
    /// When each segment starts: its keyframe's time plus the keyframe's hold.
    [[nodiscard]] std::vector<double> segmentStarts() const;
    /// Seconds keyframe `index` stays on screen beyond its frame (>= 0).
    void setHold(int index, double seconds);
    void setThumbnail(int index, const QImage& image);

    /// Frame size (square) and rate of the tweens and of the project.
    [[nodiscard]] int frameSize() const { return frameSize_; }
    void setFrameSize(int pixels);
    [[nodiscard]] double fps() const { return fps_; }
    void setFps(double fps);
    /// Focus keyframe and distortion of the fisheye time warp; distortion 0 = off.
    [[nodiscard]] int fisheyeFocus() const { return fisheyeFocus_; }
    [[nodiscard]] double fisheyeDistortion() const { return fisheyeDistortion_; }
    void setFisheye(int focus, double distortion);

    /// The animation of these keyframes seen through the studio's volume and camera, and
    /// through its clipping as a lone key at 0 while the clipping track is empty.
    /// Throws InputError (through timeline::validate) when it is not a valid animation.
    [[nodiscard]] timeline::Animation toAnimation(const StudioModel& studio) const;
    /// The options the timeline's and the comparison's tweens run with: the studio's edit
    /// population, and its generation limit within the tween's own cap (an in-between starts
    /// from the frame before it and needs fewer: TweenOptions::optimizer).
    [[nodiscard]] static timeline::SequenceOptions tweenOptions(const StudioModel& studio);
    /// Takes a loaded project's keyframes, segments, LOD merges, size, rate and fisheye
    /// (thumbnails are re-made, tweens dropped).
    void setFromAnimation(const timeline::Animation& animation);

    [[nodiscard]] const std::vector<timeline::Frame>& frames() const { return sequence_.frames; }
    [[nodiscard]] const std::vector<QImage>& frameImages() const { return frameImages_; }
    /// Seconds each frame stays on screen, by timeline::frameDurations (the export's rule).
    [[nodiscard]] std::vector<double> displayDurations() const;
    void setFrames(std::vector<timeline::Frame> frames);

    /// The camera, clipping and caption tracks (project version 2). Keys past the timeline's
    /// end (after a keyframe went) stay here and are left out of toAnimation.
    [[nodiscard]] const timeline::Tracks& tracks() const { return tracks_; }
    /// Replaces the tracks without undo (SetTracksCommand calls it); the tweens stay, so that
    /// a drag does not throw them away at every step (Generate renders them with the tracks).
    void setTracks(const timeline::Tracks& tracks);
    /// The TF track's key times and the animation's end (seconds), by timeline::keyTimes and
    /// timeline::animationEnd.
    [[nodiscard]] std::vector<double> keyTimes() const;
    [[nodiscard]] double end() const;

    /// Counts every change of what the project file holds (keyframes, segments, holds, size,
    /// rate, fisheye, tracks): work started on one revision can tell that the timeline moved on.
    [[nodiscard]] quint64 revision() const { return revision_; }
    /// Changes when the keyframes themselves change (added, removed, restored, replaced), not
    /// with their settings: an undo step on segments can tell whether they are still its own.
    [[nodiscard]] quint64 keyframeSerial() const { return keyframeSerial_; }
    /// For undo commands of keyframe changes: the serial their change had when first made, so
    /// that the steps around them still recognise their segments after an undo or a redo.
    void setKeyframeSerial(quint64 serial) { keyframeSerial_ = serial; }

  signals:
    void keyframesChanged();
    void segmentsChanged();
    void thumbnailChanged(int index);
    void framesChanged();
    void settingsChanged();   ///< the frame size or rate
    void durationsChanged();  ///< a hold, the rate or the fisheye
    void revisionChanged();
    void tracksChanged();

  private:
    void bump();
    /// An animation with only what the key times depend on (rate, segments, holds).
    [[nodiscard]] timeline::Animation timing() const;

    std::vector<timeline::Keyframe> keys_;
    std::vector<timeline::Segment> segments_;
    std::vector<timeline::LodMerge> lod_;  ///< the file's merges, kept while the keys stay
    timeline::Tracks tracks_;
    std::vector<QImage> thumbs_;
    timeline::Sequence sequence_;
    std::vector<QImage> frameImages_;
    int frameSize_ = 128;
    double fps_ = 30.0;
    int fisheyeFocus_ = 0;
    double fisheyeDistortion_ = 0.0;
    quint64 revision_ = 0;
    quint64 keyframeSerial_ = 0;
    quint64 serials_ = 0;  ///< the last serial handed out: a change never reuses one
};

}  // namespace tfs::gui
