#include "tf_curve_editor.h"

#include <QColorDialog>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace tfs::gui {
namespace {

constexpr double kRadius = 6.0;  // handle radius in pixels

QColor toQColor(const Rgb& c) { return QColor::fromRgbF(c[0], c[1], c[2]); }

}  // namespace

TfCurveEditor::TfCurveEditor(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 180);
    setMouseTracking(false);
}

void TfCurveEditor::setTf(const TransferFunction1D& tf) {
    tf_ = tf;
    update();
}

void TfCurveEditor::setHistogram(std::vector<std::size_t> counts, double lo, double hi) {
    histogram_ = std::move(counts);
    setRange(lo, hi);
}

void TfCurveEditor::setRange(double lo, double hi) {
    lo_ = lo;
    hi_ = hi > lo ? hi : lo + 1;
    update();
}

QRectF TfCurveEditor::curveArea() const { return QRectF(10, 10, width() - 20, height() - 60); }

QRectF TfCurveEditor::colourArea() const { return QRectF(10, height() - 40, width() - 20, 22); }

double TfCurveEditor::toValue(double px) const {
    const QRectF a = curveArea();
    return lo_ + (px - a.left()) / a.width() * (hi_ - lo_);
}

double TfCurveEditor::toPx(double value) const {
    const QRectF a = curveArea();
    return a.left() + (value - lo_) / (hi_ - lo_) * a.width();
}

QPointF TfCurveEditor::opacityPos(std::size_t i) const {
    const QRectF a = curveArea();
    return {toPx(tf_.opacity[i].x), a.bottom() - tf_.opacity[i].alpha * a.height()};
}

int TfCurveEditor::hitOpacity(QPointF pos) const {
    for (std::size_t i = 0; i < tf_.opacity.size(); ++i)
        if (QLineF(pos, opacityPos(i)).length() <= kRadius + 2) return int(i);
    return -1;
}

int TfCurveEditor::hitColour(QPointF pos) const {
    const QRectF bar = colourArea();
    if (pos.y() < bar.top() - 4 || pos.y() > bar.bottom() + 8) return -1;
    for (std::size_t i = 0; i < tf_.color.size(); ++i)
        if (std::abs(pos.x() - toPx(tf_.color[i].x)) <= kRadius) return int(i);
    return -1;
}

void TfCurveEditor::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().window());
    const QRectF a = curveArea();
    p.fillRect(a, QColor(30, 30, 36));
    if (!histogram_.empty()) {
        // Log counts: CT air and soft tissue peaks would otherwise flatten everything else.
        const double top =
            std::log1p(double(*std::max_element(histogram_.begin(), histogram_.end())));
        const double w = a.width() / histogram_.size();
        for (std::size_t i = 0; i < histogram_.size(); ++i) {
            const double h = top > 0 ? std::log1p(double(histogram_[i])) / top * a.height() : 0;
            p.fillRect(QRectF(a.left() + i * w, a.bottom() - h, w + 0.5, h), QColor(90, 90, 110));
        }
    }
    QPainterPath curve;
    for (std::size_t i = 0; i < tf_.opacity.size(); ++i)
        i == 0 ? curve.moveTo(opacityPos(i)) : curve.lineTo(opacityPos(i));
    p.setPen(QPen(QColor(255, 210, 80), 2));
    p.drawPath(curve);
    for (std::size_t i = 0; i < tf_.opacity.size(); ++i) {
        p.setBrush(toQColor(tf_.colorAt(tf_.opacity[i].x)));
        p.setPen(QPen(int(i) == dragOpacity_ ? Qt::white : QColor(255, 210, 80), 1.5));
        p.drawEllipse(opacityPos(i), kRadius, kRadius);
    }
    const QRectF bar = colourArea();
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (const ColorPoint& c : tf_.color)
        gradient.setColorAt(std::clamp((c.x - lo_) / (hi_ - lo_), 0.0, 1.0), toQColor(c.rgb));
    p.setPen(Qt::NoPen);
    p.fillRect(bar, gradient);
    for (std::size_t i = 0; i < tf_.color.size(); ++i) {
        const double x = toPx(tf_.color[i].x);
        const QPointF tri[] = {
            {x, bar.bottom()}, {x - 5, bar.bottom() + 9}, {x + 5, bar.bottom() + 9}};
        p.setBrush(toQColor(tf_.color[i].rgb));
        p.setPen(QPen(int(i) == dragColour_ ? Qt::white : Qt::black, 1));
        p.drawPolygon(tri, 3);
    }
    p.setPen(palette().text().color());
    p.drawText(QRectF(a.left(), a.top(), a.width(), 16), Qt::AlignLeft,
               QStringLiteral(" %1").arg(lo_, 0, 'f', 0));
    p.drawText(QRectF(a.left(), a.top(), a.width() - 4, 16), Qt::AlignRight,
               QStringLiteral("%1").arg(hi_, 0, 'f', 0));
}

void TfCurveEditor::mousePressEvent(QMouseEvent* event) {
    const QPointF pos = event->position();
    before_ = tf_;
    if (event->button() == Qt::RightButton) {
        const int hit = hitOpacity(pos);
        const int hitC = hitColour(pos);
        if (hit >= 0 && tf_.opacity.size() > 1) {
            tf_.opacity.erase(tf_.opacity.begin() + hit);
        } else if (hitC >= 0 && tf_.color.size() > 1) {
            tf_.color.erase(tf_.color.begin() + hitC);
        } else {
            return;
        }
        update();
        emit tfChanging(tf_);
        emit tfEdited(before_, tf_);
        return;
    }
    dragOpacity_ = hitOpacity(pos);
    dragColour_ = dragOpacity_ < 0 ? hitColour(pos) : -1;
    update();
}

void TfCurveEditor::mouseMoveEvent(QMouseEvent* event) {
    const QPointF pos = event->position();
    const QRectF a = curveArea();
    auto clampBetween = [](double x, double lo, double hi) { return std::clamp(x, lo, hi); };
    if (dragOpacity_ >= 0) {
        auto& pts = tf_.opacity;
        const std::size_t i = dragOpacity_;
        // Points keep their order: a point moves between its neighbours only.
        const double lo = i > 0 ? pts[i - 1].x : lo_, hi = i + 1 < pts.size() ? pts[i + 1].x : hi_;
        pts[i].x = clampBetween(toValue(pos.x()), lo, hi);
        pts[i].alpha = std::clamp((a.bottom() - pos.y()) / a.height(), 0.0, 1.0);
    } else if (dragColour_ >= 0) {
        auto& pts = tf_.color;
        const std::size_t i = dragColour_;
        const double lo = i > 0 ? pts[i - 1].x : lo_, hi = i + 1 < pts.size() ? pts[i + 1].x : hi_;
        pts[i].x = clampBetween(toValue(pos.x()), lo, hi);
    } else {
        return;
    }
    update();
    emit tfChanging(tf_);
}

void TfCurveEditor::mouseReleaseEvent(QMouseEvent*) {
    const bool dragged = dragOpacity_ >= 0 || dragColour_ >= 0;
    dragOpacity_ = dragColour_ = -1;
    update();
    if (dragged &&
        (before_.opacity.size() != tf_.opacity.size() ||
         !std::equal(before_.opacity.begin(), before_.opacity.end(), tf_.opacity.begin(),
                     [](const OpacityPoint& l, const OpacityPoint& r) {
                         return l.x == r.x && l.alpha == r.alpha;
                     }) ||
         before_.color.size() != tf_.color.size() ||
         !std::equal(before_.color.begin(), before_.color.end(), tf_.color.begin(),
                     [](const ColorPoint& l, const ColorPoint& r) { return l.x == r.x; })))
        emit tfEdited(before_, tf_);
}

void TfCurveEditor::mouseDoubleClickEvent(QMouseEvent* event) {
    const QPointF pos = event->position();
    before_ = tf_;
    if (const int c = hitColour(pos); c >= 0) {
        const QColor picked = QColorDialog::getColor(toQColor(tf_.color[c].rgb), this);
        if (!picked.isValid()) return;
        tf_.color[c].rgb = {float(picked.redF()), float(picked.greenF()), float(picked.blueF())};
    } else if (colourArea().adjusted(0, -4, 0, 8).contains(pos)) {
        const double x = toValue(pos.x());
        auto at = std::lower_bound(tf_.color.begin(), tf_.color.end(), x,
                                   [](const ColorPoint& c, double v) { return c.x < v; });
        tf_.color.insert(at, ColorPoint{x, tf_.colorAt(x)});
    } else if (curveArea().contains(pos) && hitOpacity(pos) < 0) {
        const QRectF a = curveArea();
        OpacityPoint point;
        point.x = toValue(pos.x());
        point.alpha = std::clamp((a.bottom() - pos.y()) / a.height(), 0.0, 1.0);
        auto at = std::lower_bound(tf_.opacity.begin(), tf_.opacity.end(), point.x,
                                   [](const OpacityPoint& o, double v) { return o.x < v; });
        tf_.opacity.insert(at, point);
    } else {
        return;
    }
    update();
    emit tfChanging(tf_);
    emit tfEdited(before_, tf_);
}

}  // namespace tfs::gui
