#pragma once
// The time ruler under the timeline preview: one cell per frame, as wide as the frame's display
// duration (holds and the fisheye warp included), keyframes marked, the current frame outlined.
// Clicking a cell selects that frame.
#include <QWidget>
#include <vector>

namespace tfs::gui {

class DurationRuler : public QWidget {
    Q_OBJECT
  public:
    explicit DurationRuler(QWidget* parent = nullptr);

    void setFrames(std::vector<double> durations, std::vector<bool> keyframes);
    void setCurrent(int frame);
    QSize sizeHint() const override { return {400, 36}; }

  signals:
    void frameClicked(int frame);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

  private:
    [[nodiscard]] std::vector<double> edges() const;  ///< x of each cell's left edge, then end

    std::vector<double> durations_;
    std::vector<bool> keyframes_;
    int current_ = -1;
};

}  // namespace tfs::gui
