#pragma once
// The 1D TF editor: the opacity curve over the volume's log histogram, a value axis in the
// data's units and the colour stops on a bar below it. Drag a point to move it, double-click to
// add one, right-click to delete one; double-click a colour stop to pick its colour. A click
// selects a point (TfPointEditor types its numbers); the line above the plot reads out the
// value and opacity under the cursor. While dragging, tfChanging() previews; the release sends
// tfEdited() once, so a drag is one undo step. The value range shown (the window) is the data's
// unless setRange() narrows it.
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
    /// The value range shown (the window); the TF itself is unchanged. Until fitRange() the
    /// window stays as set; a fitted one follows each new TF's points.
    void setRange(double lo, double hi);
    [[nodiscard]] double rangeLow() const { return lo_; }
    [[nodiscard]] double rangeHigh() const { return hi_; }
    /// The data's range (the histogram's).
    [[nodiscard]] double dataLow() const { return dataLo_; }
    [[nodiscard]] double dataHigh() const { return dataHi_; }
    /// Shows the data's range and every point of the TF (a preset's points may lie beyond the
    /// data, e.g. at 3071 HU): what the window opens on and returns to.
    void fitRange();
    /// The unit of the value axis ("HU" for CT; empty for plain data values).
    void setUnit(const QString& unit);
    [[nodiscard]] const QString& unit() const { return unit_; }
    /// The value axis's tick positions (round numbers inside the window) and their labels.
    [[nodiscard]] std::vector<double> valueTicks() const;
    [[nodiscard]] static QString tickLabel(double value);
    /// What the line above the plot shows for the cursor (empty when it is elsewhere).
    [[nodiscard]] const QString& readout() const { return readout_; }

    /// The selected opacity point (-1 when none).
    [[nodiscard]] int selectedPoint() const { return selected_; }
    void selectPoint(int index);
    /// Moves an opacity point to (value, alpha), kept between its neighbours and in 0..1: one
    /// undo step (tfChanging then tfEdited).
    void setPoint(int index, double value, double alpha);
    /// Whether a histogram has arrived (it is computed by a worker after the volume opens).
    [[nodiscard]] bool hasHistogram() const { return !histogram_.empty(); }
    QSize sizeHint() const override { return {640, 300}; }

    /// Widget coordinates of an opacity point (tests drive the editor through them).
    [[nodiscard]] QPointF opacityPos(std::size_t index) const;
    [[nodiscard]] QRectF curveArea() const;
    [[nodiscard]] QRectF colourArea() const;

  signals:
    void selectionChanged(int index);
    void rangeChanged(double lo, double hi);
    void tfChanging(const tfs::TransferFunction1D& tf);
    void tfEdited(const tfs::TransferFunction1D& before, const tfs::TransferFunction1D& after);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;

  private:
    [[nodiscard]] double toValue(double px) const;
    [[nodiscard]] double toPx(double value) const;
    [[nodiscard]] int hitOpacity(QPointF pos) const;
    [[nodiscard]] int hitColour(QPointF pos) const;
    void updateReadout(QPointF pos);
    void applyRange(double lo, double hi);
    void drawAxes(QPainter& p) const;

    TransferFunction1D tf_, before_;
    std::vector<std::size_t> histogram_;
    double lo_ = 0, hi_ = 1, dataLo_ = 0, dataHi_ = 1;
    QString unit_, readout_;
    int dragOpacity_ = -1, dragColour_ = -1, selected_ = -1;
    bool fitted_ = true;  ///< the window is fitRange()'s, not one the user chose
};

}  // namespace tfs::gui
