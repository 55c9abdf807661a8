#pragma once
// A source image with its selection: the rectangle tool (drag) and lazy-snapping strokes
// (left = foreground, right = background) in image pixels, the current mask drawn over it.
// The image pixels are those of the edit-size image the selection is made on; what is drawn may
// be a copy of the same view rendered at the shown size, so that it is sharp.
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

    /// The image the selection is made on (edit size): its pixels are the tools' pixels.
    void setImage(const QImage& image);
    /// The same view rendered at the shown size, drawn in place of the edit-size image; a null
    /// image draws the edit-size one again.
    void setDisplayImage(const QImage& image);
    /// What is drawn: the display copy when there is one, else the edit-size image.
    [[nodiscard]] const QImage& shownImage() const { return display_.isNull() ? image_ : display_; }
    /// The side of the shown image in device pixels: the size a display copy should have.
    [[nodiscard]] int shownSide() const;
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
    /// The shown image's side changed (device pixels).
    void shownSizeChanged(int side);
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
    void resizeEvent(QResizeEvent* event) override;

  private:
    QImage image_, display_, overlay_;
    Tool tool_ = Tool::Rectangle;
    bool dragging_ = false, foreground_ = true;
    QPoint start_, current_;  ///< image pixels
    std::vector<QPoint> stroke_;
    std::vector<QPoint> path_, preview_;
};

}  // namespace tfs::gui
