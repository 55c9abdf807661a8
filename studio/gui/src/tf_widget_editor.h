#pragma once
// The 2D TF editor: Kniss inverted-triangle widgets over the (data value x gradient magnitude)
// plane, drawn over the grey log histogram of the volume's (value, gradient) pairs. Drag a widget's
// apex to move it along the values, drag its top-right corner to change its width and height;
// double-click to add a widget, right-click to delete one. A drag is one tfEdited() (one undo
// step); tfChanging() previews while dragging.
#include <QImage>
#include <QWidget>

#include "tfs/tf/transfer_function.h"

namespace tfs::gui {

class TfWidgetEditor : public QWidget {
    Q_OBJECT
  public:
    explicit TfWidgetEditor(QWidget* parent = nullptr);

    void setTf(const TransferFunction2D& tf);
    [[nodiscard]] const TransferFunction2D& tf() const { return tf_; }
    /// Data-value range (x) and the top of the gradient-magnitude axis (y).
    void setRange(double valueMin, double valueMax, double gradientMax);
    /// The value x gradient histogram image (histogramImage()) drawn behind the widgets; a null
    /// image draws none.
    void setHistogram(const QImage& image);
    [[nodiscard]] const QImage& histogram() const { return histogram_; }
    QSize sizeHint() const override { return {640, 300}; }

    /// Widget coordinates of a widget's apex and of its top-right corner (tests use them).
    [[nodiscard]] QPointF apexPos(std::size_t index) const;
    [[nodiscard]] QPointF cornerPos(std::size_t index) const;
    [[nodiscard]] QRectF plotArea() const;

  signals:
    void tfChanging(const tfs::TransferFunction2D& tf);
    void tfEdited(const tfs::TransferFunction2D& before, const tfs::TransferFunction2D& after);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

  private:
    enum class Handle { None, Apex, Corner };
    [[nodiscard]] QPointF toPx(double value, double gradient) const;
    [[nodiscard]] double toValue(double x) const;
    [[nodiscard]] double toGradient(double y) const;

    TransferFunction2D tf_, before_;
    QImage histogram_;
    double vMin_ = 0, vMax_ = 1, gMax_ = 1;
    int drag_ = -1;
    Handle handle_ = Handle::None;
};

}  // namespace tfs::gui
