#include "viewport_widget.h"

#include <QMouseEvent>
#include <QPainter>
#include <QSettings>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "render_controller.h"
#include "studio_model.h"
#include "tfs/core/camera_motion.h"
#include "tfs/core/views.h"

namespace tfs::gui {
namespace {

constexpr double kDegreesPerPixel = 0.5;  // a drag across the viewport turns the head round
constexpr double kMinZoom = 0.2, kMaxZoom = 20.0;

}  // namespace

OrbitMode orbitMode() {
    return QSettings().value("view/orbit").toString() == "trackball" ? OrbitMode::Trackball
                                                                     : OrbitMode::Turntable;
}

void setOrbitMode(OrbitMode mode) {
    QSettings().setValue("view/orbit", mode == OrbitMode::Trackball ? "trackball" : "turntable");
}

ViewportWidget::ViewportWidget(QWidget* parent) : QWidget(parent) {
    setMinimumSize(128, 128);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    placeholder_ = tr("Open a volume (File > Open Volume or drop a file here)");
    setToolTip(tr("Left drag: rotate; right drag or wheel: zoom; middle or Shift+left drag: pan"));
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
    if (dragButton_ != Qt::NoButton) return;
    if (event->button() != Qt::LeftButton && event->button() != Qt::RightButton &&
        event->button() != Qt::MiddleButton)
        return;
    dragButton_ = event->button();
    panning_ = dragButton_ == Qt::MiddleButton ||
               (dragButton_ == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
    dragStart_ = camera_;
    mode_ = orbitMode();
    last_ = event->position().toPoint();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    if (dragButton_ == Qt::NoButton) return;
    const QPoint now = event->position().toPoint();
    const QPoint d = now - last_;
    last_ = now;
    if (d.isNull()) return;
    if (panning_) {
        // The volume follows the cursor: a pixel is 2 / (zoom * side) bounding radii.
        const double perPixel = 2.0 / (camera_.zoom * std::max(1, imageRect().height()));
        camera_.panX -= perPixel * d.x();
        camera_.panY += perPixel * d.y();
    } else if (dragButton_ == Qt::RightButton) {
        // Up the screen magnifies, as a wheel turned away from the user.
        camera_.zoom = std::clamp(camera_.zoom * std::pow(1.01, -d.y()), kMinZoom, kMaxZoom);
    } else {
        // The surface under the cursor follows it: dragging right turns the head to its left.
        const double horizontal = -kDegreesPerPixel * d.x(), vertical = kDegreesPerPixel * d.y();
        camera_ = mode_ == OrbitMode::Turntable ? turntable(camera_, up_, horizontal, vertical)
                                                : trackball(camera_, horizontal, vertical);
    }
    emit cameraEdited(camera_, true);
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != dragButton_) return;
    dragButton_ = Qt::NoButton;
    emit cameraMoved(dragStart_, camera_, false);
}

void ViewportWidget::resizeEvent(QResizeEvent*) {
    emit shownSizeChanged(int(imageRect().width() * devicePixelRatioF()));
}

void ViewportWidget::showEvent(QShowEvent*) {
    emit shownSizeChanged(int(imageRect().width() * devicePixelRatioF()));
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    const Camera before = camera_;
    camera_.zoom = std::clamp(camera_.zoom * std::pow(1.1, steps), kMinZoom, kMaxZoom);
    emit cameraMoved(before, camera_, true);
    event->accept();
}

void connectCameraMoves(ViewportWidget* viewport, StudioModel* model, RenderController* renders) {
    QObject::connect(viewport, &ViewportWidget::cameraMoved, renders,
                     [renders](const Camera& before, const Camera& after, bool zoomOnly) {
                         renders->moveCamera(before, after,
                                             zoomOnly ? ViewportWidget::tr("Zoom")
                                                      : ViewportWidget::tr("Move view"),
                                             zoomOnly);
                     });
    const auto syncAxis = [viewport, model] {
        if (model->volume()) viewport->setUpAxis(superiorAxis(model->volume()->volume()));
    };
    QObject::connect(model, &StudioModel::volumeChanged, viewport, syncAxis);
    syncAxis();
    // A window being resized sends many sizes: render once it settles.
    auto* settle = new QTimer(viewport);
    settle->setSingleShot(true);
    settle->setInterval(150);
    QObject::connect(viewport, &ViewportWidget::shownSizeChanged, settle,
                     [settle](int) { settle->start(); });
    QObject::connect(settle, &QTimer::timeout, renders, [viewport, renders] {
        if (!viewport->isVisible()) return;
        const int side = int(viewport->imageRect().width() * viewport->devicePixelRatioF());
        const int full = std::clamp(side / 16 * 16, 128, kMaxViewportRender);
        renders->setViewportSizes(full, std::min(full, kMaxDragRender), true);
    });
}

}  // namespace tfs::gui
