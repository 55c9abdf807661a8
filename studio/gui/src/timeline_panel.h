#pragma once
// The timeline editor: keyframe thumbnails, per-segment method and frame count, tween
// generation with progress and cancel, and a preview to scrub or play at the display durations.
#include <QWidget>
#include <memory>
#include <vector>

#include "tfs/core/views.h"
#include "tfs/timeline/tween.h"
#include "track_edit.h"

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace tfs::gui {

class AsyncRenderer;
class DurationRuler;
class SegmentTable;
class TrackView;
class StudioModel;
class TimelineModel;
class TweenRunner;
class VoteTable;
class ViewportWidget;

class TimelinePanel : public QWidget {
    Q_OBJECT
  public:
    TimelinePanel(StudioModel* studio, TimelineModel* timeline, QWidget* parent = nullptr);
    ~TimelinePanel() override;

    [[nodiscard]] TweenRunner* runner() const { return runner_; }
    [[nodiscard]] QSlider* scrubber() const { return scrub_; }
    [[nodiscard]] QPushButton* generateButton() const { return generate_; }
    [[nodiscard]] QListWidget* keyframeStrip() const { return keys_; }
    [[nodiscard]] QPushButton* removeKeyframeButton() const { return removeKey_; }
    [[nodiscard]] SegmentTable* segmentTable() const { return table_; }
    [[nodiscard]] AsyncRenderer* thumbnailRenderer() const { return thumbs_; }
    [[nodiscard]] VoteTable* voteTable() const { return votes_; }
    [[nodiscard]] DurationRuler* ruler() const { return ruler_; }
    [[nodiscard]] QSpinBox* frameSizeBox() const { return frameSize_; }
    [[nodiscard]] QDoubleSpinBox* fpsBox() const { return fps_; }
    [[nodiscard]] QDoubleSpinBox* distortionBox() const { return distortion_; }
    [[nodiscard]] QDoubleSpinBox* holdBox() const { return hold_; }
    [[nodiscard]] TrackView* trackView() const { return tracks_; }
    [[nodiscard]] QPushButton* keyCameraButton() const { return keyCamera_; }
    [[nodiscard]] QPushButton* keyClippingButton() const { return keyClipping_; }
    [[nodiscard]] QPushButton* captionButton() const { return keyCaption_; }
    /// Ready-made camera moves (camera_moves.h): a menu of a turntable and orbits to views.
    [[nodiscard]] QToolButton* cameraMoveButton() const { return cameraMove_; }
    [[nodiscard]] ViewportWidget* preview() const { return preview_; }
    /// The last merge started (its keyframes and votes).
    [[nodiscard]] const timeline::LodMerge& lastMerge() const { return lastMerge_; }

  public slots:
    void addTargetAsKeyframe();
    /// Removes the selected keyframe as one undo step.
    void removeKeyframe();
    void generate();
    void showFrame(int index);
    /// Keys the studio's camera on the camera track at the playhead (replacing a key there),
    /// one undo step.
    void keyCamera();
    /// The same for the studio's clipping on the clipping track (its keys share one shape).
    void keyClipping();
    /// A caption of `text` (trimmed) shown for `duration` seconds at time t (s), replacing one
    /// there; one undo step. error() for a blank text, a duration that is not positive or a
    /// time outside the animation.
    void addCaption(const QString& text, double duration, double t);
    /// Caption key `index` gets `text` and `duration` (its time stays); one undo step, checked
    /// as addCaption.
    void editCaption(int index, const QString& text, double duration);
    /// The caption dialog: for the selected caption key when there is one, else for a new
    /// caption at the playhead.
    void openCaptionDialog();
    /// A 360-degree turntable about the volume's superior axis from the view's camera, from the
    /// playhead to the end: one undo step (the camera keys in between give way).
    void addTurntable();
    /// An eased orbit from the view's camera at the playhead to `view` at the end: one undo step.
    void addOrbitTo(NamedView view);
    /// LOD: fuses the selected successive keyframes into one with the votes of the vote table,
    /// in the background.
    /// Returns false (with a message) when the selection is not a run of two or more.
    bool mergeSelected();
    [[nodiscard]] bool merging() const { return merging_; }

  private:
    // The constructor's steps: the widgets' ranges, the layout, then the connections by area.
    void configureWidgets();
    void buildLayout();
    void connectKeyframes();
    void connectRuler();
    void connectRunner();
    void connectPlayback();
    void connectTracks();
    /// Puts `key` at time t on its track as one undo step; error() when it cannot go.
    void addTrackKey(AnyTrackKey key, const QString& text, double t);

    void rebuildKeyframes();
    /// The tracks replaced by `after` as one undo step named `text`.
    void pushTracks(const timeline::Tracks& after, const QString& text);
    /// Shows the model's size, rate, fisheye (focus = the selected keyframe) and hold.
    void showSettings();
    void renderThumbnails();
    void updateRuler();
    void updateVotes();

    StudioModel* studio_;
    TimelineModel* timeline_;
    TweenRunner* runner_;
    AsyncRenderer* thumbs_;
    QListWidget* keys_;
    QPushButton* addKey_;
    QPushButton* removeKey_;
    QPushButton* mergeKeys_;
    SegmentTable* table_;
    QPushButton* generate_;
    QPushButton* cancel_;
    QPushButton* play_;
    QProgressBar* progress_;
    QSlider* scrub_;
    QLabel* frameLabel_;
    ViewportWidget* preview_;
    DurationRuler* ruler_;
    TrackView* tracks_;
    QPushButton* keyCamera_;
    QPushButton* keyClipping_;
    QPushButton* keyCaption_;
    QToolButton* cameraMove_;
    QSpinBox* frameSize_;
    QDoubleSpinBox* fps_;
    QDoubleSpinBox* distortion_;
    QDoubleSpinBox* hold_;
    QTimer* timer_;
    VoteTable* votes_;
    timeline::LodMerge lastMerge_;
    double holdAtPress_ = 0;
    int retimeKey_ = -1;  ///< the keyframe being retimed on the ruler, or -1
    bool merging_ = false;
};

}  // namespace tfs::gui
