#pragma once
// A source image with its selection: the rectangle tool (drag) and lazy-snapping strokes
// (left = foreground, right = background) in image pixels, the current mask drawn over it.
#include <QImage>
#include <QPoint>
#include <QWidget>
#include <optional>
#include <vector>

#include "tfs/core/image.h"

namespace tfs::gui {

class SelectionCanvas : public QWidget {
    Q_OBJECT
  public:
    enum class Tool { Rectangle, Strokes, Scissors };
    explicit SelectionCanvas(QWidget* parent = nullptr);

    void setImage(const QImage& image);
    void setMask(const std::optional<Mask>& mask);
    void setTool(Tool tool);
    /// The scissors' path so far and its live continuation to the pointer, in image pixels.
    void setPath(std::vector<QPoint> fixed, std::vector<QPoint> preview);
    [[nodiscard]] Tool tool() const { return tool_; }
    [[nodiscard]] QRect imageRect() const;
    /// Widget position -> image pixel (clamped into the image).
    [[nodiscard]] QPoint toImage(QPointF widgetPos) const;
    QSize sizeHint() const override { return {200, 200}; }

  signals:
    /// In image pixels, normalised; shift held = add to the mask, ctrl = subtract from it.
    void rectangleDrawn(const QRect& rect, Qt::KeyboardModifiers modifiers);
    /// Scissors: a click fixes a point, the pointer's moves preview, a double-click closes.
    void pointClicked(const QPoint& p);
    void pointerMoved(const QPoint& p);
    void pathClosed();
    /// A stroke in image pixels; foreground = left button.
    void strokeDrawn(const std::vector<QPoint>& points, bool foreground);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

  private:
    QImage image_, overlay_;
    Tool tool_ = Tool::Rectangle;
    bool dragging_ = false, foreground_ = true;
    QPoint start_, current_;  ///< image pixels
    std::vector<QPoint> stroke_;
    std::vector<QPoint> path_, preview_;
};

}  // namespace tfs::gui
