#include "tf_widget_editor.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <algorithm>

namespace tfs::gui {
namespace {

constexpr double kHandle = 6.0;

QColor toQColor(const Rgb& c, double alpha) {
    return QColor::fromRgbF(c[0], c[1], c[2], std::clamp(alpha, 0.0, 1.0));
}

}  // namespace

TfWidgetEditor::TfWidgetEditor(QWidget* parent) : QWidget(parent) { setMinimumSize(320, 180); }

void TfWidgetEditor::setTf(const TransferFunction2D& tf) {
    tf_ = tf;
    update();
}

void TfWidgetEditor::setRange(double valueMin, double valueMax, double gradientMax) {
    vMin_ = valueMin;
    vMax_ = valueMax > valueMin ? valueMax : valueMin + 1;
    gMax_ = gradientMax > 0 ? gradientMax : 1;
    update();
}

void TfWidgetEditor::setHistogram(const QImage& image) {
    histogram_ = image;
    update();
}

QRectF TfWidgetEditor::plotArea() const { return QRectF(10, 10, width() - 20, height() - 36); }

QPointF TfWidgetEditor::toPx(double value, double gradient) const {
    const QRectF a = plotArea();
    return {a.left() + (value - vMin_) / (vMax_ - vMin_) * a.width(),
            a.bottom() - gradient / gMax_ * a.height()};
}

double TfWidgetEditor::toValue(double x) const {
    const QRectF a = plotArea();
    return vMin_ + (x - a.left()) / a.width() * (vMax_ - vMin_);
}

double TfWidgetEditor::toGradient(double y) const {
    const QRectF a = plotArea();
    return std::clamp((a.bottom() - y) / a.height() * gMax_, 0.0, gMax_);
}

QPointF TfWidgetEditor::apexPos(std::size_t i) const { return toPx(tf_.widgets[i].value, 0); }

QPointF TfWidgetEditor::cornerPos(std::size_t i) const {
    const TriangleWidget& w = tf_.widgets[i];
    return toPx(w.value + w.width / 2, w.height);
}

void TfWidgetEditor::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().window());
    const QRectF a = plotArea();
    p.fillRect(a, QColor(30, 30, 36));
    if (!histogram_.isNull()) {
        p.setRenderHint(QPainter::SmoothPixmapTransform);
        p.drawImage(a, histogram_);
    }
    for (std::size_t i = 0; i < tf_.widgets.size(); ++i) {
        const TriangleWidget& w = tf_.widgets[i];
        QPolygonF shape;
        shape << toPx(w.value - w.baseWidth / 2, 0) << toPx(w.value + w.baseWidth / 2, 0)
              << toPx(w.value + w.width / 2, w.height) << toPx(w.value - w.width / 2, w.height);
        p.setBrush(toQColor(w.rgb, 0.25 + 0.6 * w.maxOpacity));
        p.setPen(QPen(int(i) == drag_ ? Qt::white : QColor(220, 220, 230), 1.5));
        p.drawPolygon(shape);
        p.setBrush(QColor(255, 210, 80));
        p.drawEllipse(apexPos(i), kHandle, kHandle);
        p.drawRect(QRectF(cornerPos(i) - QPointF(kHandle - 1, kHandle - 1),
                          QSizeF(2 * kHandle - 2, 2 * kHandle - 2)));
    }
    p.setPen(palette().text().color());
    const QRectF labels(a.left(), a.bottom() + 4, a.width(), 18);
    p.drawText(labels, Qt::AlignLeft, QString::number(vMin_, 'f', 0));
    p.drawText(labels, Qt::AlignHCenter, tr("data value → (up: gradient magnitude)"));
    p.drawText(labels, Qt::AlignRight, QString::number(vMax_, 'f', 0));
}

void TfWidgetEditor::mousePressEvent(QMouseEvent* event) {
    const QPointF pos = event->position();
    before_ = tf_;
    drag_ = -1;
    handle_ = Handle::None;
    for (std::size_t i = 0; i < tf_.widgets.size() && drag_ < 0; ++i) {
        if (QLineF(pos, cornerPos(i)).length() <= kHandle + 2)
            drag_ = int(i), handle_ = Handle::Corner;
        else if (QLineF(pos, apexPos(i)).length() <= kHandle + 2)
            drag_ = int(i), handle_ = Handle::Apex;
    }
    if (event->button() == Qt::RightButton) {
        // validate() wants at least one widget: the last one stays.
        if (drag_ >= 0 && tf_.widgets.size() > 1) {
            tf_.widgets.erase(tf_.widgets.begin() + drag_);
            emit tfChanging(tf_);
            emit tfEdited(before_, tf_);
        }
        drag_ = -1;
        handle_ = Handle::None;
    }
    update();
}

void TfWidgetEditor::mouseMoveEvent(QMouseEvent* event) {
    if (drag_ < 0) return;
    TriangleWidget& w = tf_.widgets[drag_];
    const QPointF pos = event->position();
    if (handle_ == Handle::Apex) {
        w.value = std::clamp(toValue(pos.x()), vMin_, vMax_);
    } else {
        const double minWidth = (vMax_ - vMin_) / 500;
        w.width = std::max({2 * (toValue(pos.x()) - w.value), minWidth, w.baseWidth});
        w.height = std::max(toGradient(pos.y()), gMax_ / 500);
    }
    update();
    emit tfChanging(tf_);
}

void TfWidgetEditor::mouseReleaseEvent(QMouseEvent*) {
    const bool moved = drag_ >= 0 && handle_ != Handle::None;
    drag_ = -1;
    handle_ = Handle::None;
    update();
    if (moved) emit tfEdited(before_, tf_);
}

void TfWidgetEditor::mouseDoubleClickEvent(QMouseEvent* event) {
    if (!plotArea().contains(event->position())) return;
    before_ = tf_;
    TriangleWidget w;
    w.value = toValue(event->position().x());
    w.width = (vMax_ - vMin_) / 8;
    w.height = std::max(toGradient(event->position().y()), gMax_ / 4);
    w.rgb = {0.9f, 0.85f, 0.7f};
    w.maxOpacity = 0.5;
    tf_.widgets.push_back(w);
    update();
    emit tfChanging(tf_);
    emit tfEdited(before_, tf_);
}

}  // namespace tfs::gui
