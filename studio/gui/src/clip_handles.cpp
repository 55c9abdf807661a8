#include "clip_handles.h"

#include <QMouseEvent>
#include <QPainter>
#include <QUndoStack>
#include <cmath>

#include "studio_model.h"
#include "undo_commands.h"
#include "viewport_widget.h"

namespace tfs::gui {
namespace {

constexpr double kReach = 8;  // px around a handle that still picks it

double dot(const QPointF& a, const QPointF& b) { return a.x() * b.x() + a.y() * b.y(); }

}  // namespace

ClipHandles::ClipHandles(ViewportWidget* viewport, StudioModel* model)
    : ViewportOverlay(viewport, model) {
    connect(model_, &StudioModel::clippingChanged, this, [this] { update(); });
    connect(model_, &StudioModel::cameraChanged, this, [this] { update(); });
}

QCheckBox* ClipHandles::makeToggle(QWidget* parent) {
    return ViewportOverlay::makeToggle(
        parent, tr("Clip handles"), "clip-handles",
        tr("Drag the crop box's faces and the clip planes in the view (set them up under "
           "Clipping...); off the handles the view still turns"));
}

std::optional<QPointF> ClipHandles::toWidget(const Point3& p) const {
    if (!model_->volume()) return std::nullopt;
    std::optional<QPointF> f;
    try {
        f = projectToImage(model_->volume()->volume(), viewport_->camera(), p);
    } catch (const std::exception&) {
        return std::nullopt;  // a camera the renderer refuses: the view shows its error
    }
    if (!f) return std::nullopt;
    const QRectF r = viewport_->imageRect();
    return QPointF(r.left() + f->x() * r.width(), r.top() + f->y() * r.height());
}

QPointF ClipHandles::perMm(const ClipHandle& h) const {
    const Point3 ahead{h.at[0] + h.axis[0], h.at[1] + h.axis[1], h.at[2] + h.axis[2]};
    const auto a = toWidget(h.at), b = toWidget(ahead);
    return a && b ? *b - *a : QPointF();
}

std::optional<QPointF> ClipHandles::handlePoint(int i) const {
    if (!model_->volume()) return std::nullopt;
    const auto handles = clipHandles(model_->clipping(), model_->volume()->volume());
    if (i < 0 || i >= int(handles.size())) return std::nullopt;
    return toWidget(handles[i].at);
}

QPointF ClipHandles::pixelsPerMm(int i) const {
    if (!model_->volume()) return {};
    const auto handles = clipHandles(model_->clipping(), model_->volume()->volume());
    return i >= 0 && i < int(handles.size()) ? perMm(handles[i]) : QPointF();
}

void ClipHandles::paintEvent(QPaintEvent*) {
    if (!model_->volume() || viewport_->image().isNull()) return;
    const Clipping& c = model_->clipping();
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    if (c.box) {
        const auto& b = c.box->bounds;
        p.setPen(QPen(QColor(255, 210, 60, 200), 1.5));
        // The 12 edges join corners that differ in one coordinate (bits of the corner index).
        for (int i = 0; i < 8; ++i)
            for (int bit = 1; bit < 8; bit <<= 1) {
                const int j = i | bit;
                if (j == i) continue;
                auto corner = [&b](int k) {
                    return Point3{b[k & 1 ? 1 : 0], b[k & 2 ? 3 : 2], b[k & 4 ? 5 : 4]};
                };
                const auto a = toWidget(corner(i)), e = toWidget(corner(j));
                if (a && e) p.drawLine(*a, *e);
            }
    }
    const auto handles = clipHandles(c, model_->volume()->volume());
    for (const ClipHandle& h : handles) {
        const auto at = toWidget(h.at);
        if (!at) continue;
        const QPointF step = perMm(h);
        const double len = std::hypot(step.x(), step.y());
        const bool face = h.kind == ClipHandle::Face;
        const QColor colour = face ? QColor(255, 210, 60) : QColor(90, 220, 255);
        // A short stroke along the direction the handle moves (a plane's kept side).
        if (len > 1e-6) {
            p.setPen(QPen(colour, 2));
            p.drawLine(*at, *at + step / len * 18);
        }
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(colour);
        if (face)
            p.drawRect(QRectF(at->x() - 4, at->y() - 4, 8, 8));
        else
            p.drawEllipse(*at, 5, 5);
    }
}

void ClipHandles::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !model_->volume()) return event->ignore();
    const auto handles = clipHandles(model_->clipping(), model_->volume()->volume());
    int best = -1;
    double bestDistance = kReach;
    for (int i = 0; i < int(handles.size()); ++i)
        if (const auto at = toWidget(handles[i].at)) {
            const double d =
                std::hypot(at->x() - event->position().x(), at->y() - event->position().y());
            if (d <= bestDistance) best = i, bestDistance = d;
        }
    if (best < 0) return event->ignore();  // the view's: it orbits, pans or zooms
    dragging_ = true;
    handle_ = handles[best];
    pressAt_ = event->position();
    start_ = model_->clipping();
}

void ClipHandles::dragTo(const QPointF& at) {
    const QPointF v = perMm(handle_);
    if (dot(v, v) < 1e-6) return;  // the axis points at the eye: no screen motion moves it
    const double mm = dot(at - pressAt_, v) / dot(v, v);
    const Volume& volume = model_->volume()->volume();
    const Clipping moved = movedHandle(start_, handle_, mm, volume);
    try {
        validate(moved, volume, "clipping");
    } catch (const std::exception&) {
        return;  // e.g. the box dragged off the volume: it stays where it last was valid
    }
    model_->setClipping(moved, true);
}

void ClipHandles::mouseMoveEvent(QMouseEvent* event) {
    if (dragging_) dragTo(event->position());
}

void ClipHandles::mouseReleaseEvent(QMouseEvent* event) {
    if (!dragging_) return;
    dragging_ = false;
    dragTo(event->position());
    const Clipping after = model_->clipping();
    if (sameClipping(after, start_))
        return model_->setClipping(after);  // a click: the full-resolution view back
    model_->undoStack()->push(new SetClippingCommand(
        model_, start_, after,
        handle_.kind == ClipHandle::Face ? tr("Drag crop face") : tr("Drag clip plane")));
}

}  // namespace tfs::gui
