#pragma once
// The time ruler under the timeline preview: one cell per frame, as wide as the frame's display
// duration (holds and the fisheye warp included), keyframes marked, the current frame outlined.
// Clicking a cell selects that frame; dragging the right edge of a keyframe's cell retimes it
// (retimeStarted, then retiming with the seconds added so far, then retimeFinished).
#include <QWidget>
#include <vector>

namespace tfs::gui {

class DurationRuler : public QWidget {
    Q_OBJECT
  public:
    explicit DurationRuler(QWidget* parent = nullptr);

    /// keyOf[j]: the keyframe frame j shows, or -1 for a tween.
    void setFrames(std::vector<double> durations, std::vector<int> keyOf);
    void setCurrent(int frame);
    [[nodiscard]] const std::vector<double>& durations() const { return durations_; }
    /// The cell of frame j in widget coordinates (tests drag its edge).
    [[nodiscard]] QRectF cellRect(int frame) const;
    QSize sizeHint() const override { return {400, 36}; }

  signals:
    void frameClicked(int frame);
    void retimeStarted(int keyframe);
    void retiming(int keyframe, double addedSeconds);
    void retimeFinished(int keyframe);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

  private:
    [[nodiscard]] std::vector<double> edges() const;  ///< x of each cell's left edge, then end
    /// The keyframe whose cell's right edge is within reach of x, or -1.
    [[nodiscard]] int keyEdgeAt(double x) const;

    std::vector<double> durations_;
    std::vector<int> keyOf_;
    int current_ = -1;
    int dragKey_ = -1;
    double pressX_ = 0;
    double secondsPerPx_ = 0;  ///< the scale at the press: the ruler rescales while dragging
};

}  // namespace tfs::gui
