#pragma once
// The animation's tracks as rows on one time axis (seconds): TF (the keyframes), camera,
// clipping and captions, a marker per key and the playhead. A click selects a key (a TF key
// selects its keyframe) or, off the keys, moves the playhead; dragging a camera, clipping or
// caption key moves it in time (never past its neighbours or outside [0, end]); Delete removes
// the selected key, Ctrl+C / Ctrl+V copy it to the playhead, a double-click on a caption key
// asks to edit its text. Each change is one undo step. Dragging a TF key (but the first) moves
// it to the frame nearest the mouse: the segment before it takes frames from the one after, so
// the next key stays (moveTfKey).
#include <QWidget>
#include <optional>
#include <vector>

#include "track_edit.h"

class QPainter;
class QUndoStack;

namespace tfs::gui {

class TimelineModel;

class TrackView : public QWidget {
    Q_OBJECT
  public:
    enum Row { TfRow = 0, CameraRow, ClippingRow, CaptionRow, kRows };

    TrackView(TimelineModel* timeline, QUndoStack* undo, QWidget* parent = nullptr);

    [[nodiscard]] double playhead() const { return playhead_; }
    void setPlayhead(double seconds);
    /// The selected key: its row and index (row -1: none).
    [[nodiscard]] int selectedRow() const { return selRow_; }
    [[nodiscard]] int selectedIndex() const { return selIndex_; }
    void select(int row, int index);
    /// Where key `index` of `row` is drawn (tests click and drag it).
    [[nodiscard]] QPointF keyPoint(int row, int index) const;
    [[nodiscard]] double xOf(double seconds) const;
    [[nodiscard]] double timeAt(double x) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

  public slots:
    /// Remove the selected camera, clipping or caption key (one undo step).
    void deleteSelected();
    void copySelected();
    /// Puts the copied key at the playhead (one undo step); error() when the time is taken.
    void paste();

  signals:
    void playheadMoved(double seconds);
    void keyframeSelected(int keyframe);
    /// Caption key `index` was double-clicked (the panel opens its dialog).
    void captionActivated(int index);
    void error(const QString& message);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

  private:
    [[nodiscard]] double span() const;  ///< seconds the axis shows: the end, 1 s without one
    [[nodiscard]] QRectF rowRect(int row) const;
    [[nodiscard]] int count(int row) const;
    [[nodiscard]] double time(int row, int index) const;
    /// The key drawn within reach of `point`: (row, index), or row -1.
    [[nodiscard]] std::pair<int, int> keyNear(const QPointF& point) const;
    /// Re-reads the tweened frames' start times and display durations. The axis runs in the
    /// exported video's time like the duration ruler, so a fisheye warps it too (keys keep
    /// their times; the frames near the focus get wider). No fisheye or frames: no warp.
    void updateWarp();
    /// Animation time (the keys') to video time and back, linear within each frame.
    [[nodiscard]] double shown(double seconds) const;
    [[nodiscard]] double unshown(double videoSeconds) const;
    void paintCaptions(QPainter& p, const QRectF& row, const QColor& colour) const;

    TimelineModel* timeline_;
    QUndoStack* undo_;
    double playhead_ = 0;
    int selRow_ = -1, selIndex_ = -1;
    bool dragging_ = false;
    bool travelled_ = false;  ///< the drag went beyond the start distance: a move, not a click
    double pressX_ = 0;
    timeline::Tracks dragStart_;
    std::vector<timeline::Segment> dragSegments_;  ///< a TF key's drag: the segments at the press
    std::vector<double> dragStarts_;               ///< when they started then
    double dragSpan_ = 1;                          ///< the axis's span then
    [[nodiscard]] bool tfDrag() const { return dragging_ && selRow_ == TfRow; }
    std::optional<AnyTrackKey> clipboard_;
    std::vector<double> storyEdges_, shownEdges_;  ///< frame starts and the end; empty: no warp
};

}  // namespace tfs::gui
