#include "selection_canvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>

#include "qt_image.h"

namespace tfs::gui {

SelectionCanvas::SelectionCanvas(QWidget* parent) : QWidget(parent) {
    setMinimumSize(120, 120);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setCursor(Qt::CrossCursor);
}

void SelectionCanvas::setImage(const QImage& image) {
    image_ = image;
    update();
}

void SelectionCanvas::setDisplayImage(const QImage& image) {
    display_ = image;
    update();
}

int SelectionCanvas::shownSide() const { return int(imageRect().width() * devicePixelRatioF()); }

void SelectionCanvas::resizeEvent(QResizeEvent*) { emit shownSizeChanged(shownSide()); }

void SelectionCanvas::setTool(Tool tool) {
    tool_ = tool;
    setMouseTracking(tool == Tool::Scissors);
    path_.clear();
    preview_.clear();
    update();
}

void SelectionCanvas::setPath(std::vector<QPoint> fixed, std::vector<QPoint> preview) {
    path_ = std::move(fixed);
    preview_ = std::move(preview);
    update();
}

void SelectionCanvas::setMask(const std::optional<Mask>& mask) {
    overlay_ = mask ? maskOverlay(*mask, QColor(255, 200, 0, 90)) : QImage();
    update();
}

QRect SelectionCanvas::imageRect() const {
    const int side = std::min(width(), height());
    return {(width() - side) / 2, (height() - side) / 2, side, side};
}

QPoint SelectionCanvas::toImage(QPointF pos) const {
    if (image_.isNull()) return {};
    const QRect r = imageRect();
    const int x = int((pos.x() - r.x()) * image_.width() / double(r.width()));
    const int y = int((pos.y() - r.y()) * image_.height() / double(r.height()));
    return {std::clamp(x, 0, image_.width() - 1), std::clamp(y, 0, image_.height() - 1)};
}

void SelectionCanvas::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(24, 24, 28));
    if (image_.isNull()) {
        p.setPen(QColor(160, 160, 170));
        p.drawText(rect(), Qt::AlignCenter, tr("rendering..."));
        return;
    }
    const QRect r = imageRect();
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(r, shownImage());
    // The mask is at the edit size: scaled over the same square, it covers the same pixels.
    if (!overlay_.isNull()) p.drawImage(r, overlay_);
    const double sx = r.width() / double(image_.width()), sy = r.height() / double(image_.height());
    auto toWidget = [&](QPoint q) { return QPointF(r.x() + q.x() * sx, r.y() + q.y() * sy); };
    if (dragging_ && tool_ == Tool::Rectangle) {
        p.setPen(QPen(QColor(255, 220, 0), 1.5, Qt::DashLine));
        p.drawRect(QRectF(toWidget(start_), toWidget(current_)).normalized());
    }
    if (dragging_ && tool_ == Tool::Strokes && stroke_.size() > 1) {
        p.setPen(QPen(foreground_ ? QColor(80, 220, 80) : QColor(230, 70, 70), 3));
        for (std::size_t i = 1; i < stroke_.size(); ++i)
            p.drawLine(toWidget(stroke_[i - 1]), toWidget(stroke_[i]));
    }
    auto polyline = [&](const std::vector<QPoint>& pts, QColor colour) {
        p.setPen(QPen(colour, 2));
        for (std::size_t i = 1; i < pts.size(); ++i)
            p.drawLine(toWidget(pts[i - 1]), toWidget(pts[i]));
    };
    polyline(path_, QColor(0, 230, 255));
    polyline(preview_, QColor(255, 255, 255, 160));
}

void SelectionCanvas::mouseDoubleClickEvent(QMouseEvent*) {
    if (tool_ == Tool::Scissors) emit pathClosed();
}

void SelectionCanvas::mousePressEvent(QMouseEvent* event) {
    if (image_.isNull()) return;
    if (tool_ == Tool::Scissors) {
        if (event->button() == Qt::LeftButton) emit pointClicked(toImage(event->position()));
        return;
    }
    dragging_ = true;
    foreground_ = event->button() != Qt::RightButton;
    start_ = current_ = toImage(event->position());
    stroke_ = {start_};
    update();
}

void SelectionCanvas::mouseMoveEvent(QMouseEvent* event) {
    if (tool_ == Tool::Scissors && !image_.isNull()) {
        emit pointerMoved(toImage(event->position()));
        return;
    }
    if (!dragging_) return;
    current_ = toImage(event->position());
    if (tool_ == Tool::Strokes) stroke_.push_back(current_);
    update();
}

void SelectionCanvas::mouseReleaseEvent(QMouseEvent* event) {
    if (!dragging_) return;
    dragging_ = false;
    current_ = toImage(event->position());
    if (tool_ == Tool::Rectangle) {
        const QRect box = QRect(start_, current_).normalized();
        if (box.width() > 1 && box.height() > 1) emit rectangleDrawn(box, event->modifiers());
    } else {
        stroke_.push_back(current_);
        emit strokeDrawn(stroke_, foreground_);
    }
    update();
}

}  // namespace tfs::gui
