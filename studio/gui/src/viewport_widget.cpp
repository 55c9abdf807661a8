#include "viewport_widget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace tfs::gui {

ViewportWidget::ViewportWidget(QWidget* parent) : QWidget(parent) {
    setMinimumSize(160, 160);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    placeholder_ = tr("Open a volume (File > Open Volume or drop a file here)");
}

void ViewportWidget::setImage(const QImage& image) {
    image_ = image;
    update();
}

void ViewportWidget::setPlaceholder(const QString& text) {
    placeholder_ = text;
    update();
}

QRect ViewportWidget::imageRect() const {
    const int side = std::min(width(), height());
    return {(width() - side) / 2, (height() - side) / 2, side, side};
}

void ViewportWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(24, 24, 28));
    if (image_.isNull()) {
        p.setPen(QColor(180, 180, 190));
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                   placeholder_);
        return;
    }
    // A reduced-resolution frame is drawn scaled up smoothly: blurry, never blocky or late.
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(imageRect(), image_);
}

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    dragging_ = true;
    last_ = event->position().toPoint();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!dragging_) return;
    const QPoint now = event->position().toPoint();
    const QPoint d = now - last_;
    last_ = now;
    // Half a degree per pixel: a drag across the viewport turns the head round.
    camera_.azimuth = std::remainder(camera_.azimuth - 0.5 * d.x(), 360.0);
    camera_.elevation = std::clamp(camera_.elevation + 0.5 * d.y(), -90.0, 90.0);
    emit cameraEdited(camera_, true);
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragging_) return;
    dragging_ = false;
    emit cameraEdited(camera_, false);
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    camera_.zoom = std::clamp(camera_.zoom * std::pow(1.1, steps), 0.2, 20.0);
    emit cameraEdited(camera_, false);
    event->accept();
}

}  // namespace tfs::gui
