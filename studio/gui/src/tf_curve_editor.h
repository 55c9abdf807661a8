#pragma once
// The 1D TF editor: the opacity curve over the volume's log histogram and the colour stops on a
// bar below it. Drag a point to move it, double-click to add one, right-click to delete one;
// double-click a colour stop to pick its colour. While dragging, tfChanging() previews; the
// release sends tfEdited() once, so a drag is one undo step.
#include <QWidget>
#include <optional>
#include <vector>

#include "tfs/tf/transfer_function.h"

namespace tfs::gui {

class TfCurveEditor : public QWidget {
    Q_OBJECT
  public:
    explicit TfCurveEditor(QWidget* parent = nullptr);

    void setTf(const TransferFunction1D& tf);
    [[nodiscard]] const TransferFunction1D& tf() const { return tf_; }
    /// Counts in equal bins over [lo, hi] (drawn on a log scale) and the value range shown.
    void setHistogram(std::vector<std::size_t> counts, double lo, double hi);
    void setRange(double lo, double hi);
    /// Whether a histogram has arrived (it is computed by a worker after the volume opens).
    [[nodiscard]] bool hasHistogram() const { return !histogram_.empty(); }
    QSize sizeHint() const override { return {640, 300}; }

    /// Widget coordinates of an opacity point (tests drive the editor through them).
    [[nodiscard]] QPointF opacityPos(std::size_t index) const;
    [[nodiscard]] QRectF curveArea() const;
    [[nodiscard]] QRectF colourArea() const;

  signals:
    void tfChanging(const tfs::TransferFunction1D& tf);
    void tfEdited(const tfs::TransferFunction1D& before, const tfs::TransferFunction1D& after);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

  private:
    [[nodiscard]] double toValue(double px) const;
    [[nodiscard]] double toPx(double value) const;
    [[nodiscard]] int hitOpacity(QPointF pos) const;
    [[nodiscard]] int hitColour(QPointF pos) const;

    TransferFunction1D tf_, before_;
    std::vector<std::size_t> histogram_;
    double lo_ = 0, hi_ = 1;
    int dragOpacity_ = -1, dragColour_ = -1;
};

}  // namespace tfs::gui
