#include "tf_curve_editor.h"

#include <QColorDialog>
#include <QFontMetricsF>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "tfs/export/plot.h"

namespace tfs::gui {
namespace {

constexpr double kRadius = 6.0;  // handle radius in pixels
// Margins keep the axis labels off the dark plot and a point at either end (or at opacity 1)
// whole: a handle must never be cut by the widget's edge.
constexpr double kLeft = 46, kRight = kRadius + 8, kTop = 22, kAxis = 20, kBar = 22, kBelow = 14;
constexpr double kMinTickSpacing = 70;  // pixels between value labels

QColor toQColor(const Rgb& c) { return QColor::fromRgbF(c[0], c[1], c[2]); }

}  // namespace

TfCurveEditor::TfCurveEditor(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 180);
    setMouseTracking(true);  // the readout follows the cursor
}

void TfCurveEditor::setTf(const TransferFunction1D& tf) {
    tf_ = tf;
    if (fitted_) fitRange();  // a preset's points beyond the data stay in view
    if (selected_ >= int(tf_.opacity.size())) selectPoint(-1);
    update();
    emit selectionChanged(selected_);  // the selected point's numbers may have changed
}

void TfCurveEditor::setHistogram(std::vector<std::size_t> counts, double lo, double hi) {
    histogram_ = std::move(counts);
    dataLo_ = lo;
    dataHi_ = hi > lo ? hi : lo + 1;
    fitRange();
}

void TfCurveEditor::fitRange() {
    double lo = dataLo_, hi = dataHi_;
    for (const OpacityPoint& o : tf_.opacity) lo = std::min(lo, o.x), hi = std::max(hi, o.x);
    for (const ColorPoint& c : tf_.color) lo = std::min(lo, c.x), hi = std::max(hi, c.x);
    fitted_ = true;
    applyRange(lo, hi);
}

void TfCurveEditor::setRange(double lo, double hi) {
    fitted_ = false;
    applyRange(lo, hi);
}

void TfCurveEditor::applyRange(double lo, double hi) {
    if (lo == lo_ && hi == hi_) return;
    lo_ = lo;
    hi_ = hi > lo ? hi : lo + 1;
    update();
    emit rangeChanged(lo_, hi_);
}

void TfCurveEditor::setUnit(const QString& unit) {
    unit_ = unit;
    update();
    emit rangeChanged(lo_, hi_);  // the numbers shown elsewhere take the unit
    emit selectionChanged(selected_);
}

void TfCurveEditor::selectPoint(int index) {
    selected_ = index >= 0 && index < int(tf_.opacity.size()) ? index : -1;
    update();
    emit selectionChanged(selected_);
}

void TfCurveEditor::setPoint(int index, double value, double alpha) {
    if (index < 0 || index >= int(tf_.opacity.size())) return;
    before_ = tf_;
    auto& pts = tf_.opacity;
    const std::size_t i = index;
    const double lo = i > 0 ? pts[i - 1].x : -1e300, hi = i + 1 < pts.size() ? pts[i + 1].x : 1e300;
    pts[i].x = std::clamp(value, lo, hi);
    pts[i].alpha = std::clamp(alpha, 0.0, 1.0);
    if (pts[i].x == before_.opacity[i].x && pts[i].alpha == before_.opacity[i].alpha) return;
    update();
    emit tfChanging(tf_);
    emit tfEdited(before_, tf_);
    emit selectionChanged(selected_);
}

std::vector<double> TfCurveEditor::valueTicks() const {
    // The plots' round steps (1, 2 or 5 times a power of ten), as many as fit kMinTickSpacing
    // apart.
    const double width = std::max(1.0, curveArea().width());
    return video::niceTicks(lo_, hi_, std::max(1, static_cast<int>(width / kMinTickSpacing)));
}

QString TfCurveEditor::tickLabel(double value) {
    return std::abs(value) >= 100 || value == std::round(value) ? QString::number(value, 'f', 0)
                                                                : QString::number(value, 'g', 3);
}

QRectF TfCurveEditor::curveArea() const {
    return QRectF(kLeft, kTop, width() - kLeft - kRight, height() - kTop - kAxis - kBar - kBelow);
}

QRectF TfCurveEditor::colourArea() const {
    const QRectF a = curveArea();
    return QRectF(a.left(), a.bottom() + kAxis, a.width(), kBar);
}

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
        const double bin = (dataHi_ - dataLo_) / histogram_.size();
        p.save();
        p.setClipRect(a);
        for (std::size_t i = 0; i < histogram_.size(); ++i) {
            const double h = top > 0 ? std::log1p(double(histogram_[i])) / top * a.height() : 0;
            const double x0 = toPx(dataLo_ + i * bin), x1 = toPx(dataLo_ + (i + 1) * bin);
            p.fillRect(QRectF(x0, a.bottom() - h, x1 - x0 + 0.5, h), QColor(90, 90, 110));
        }
        p.restore();
    }
    // Points outside a narrowed window are drawn only up to the plot's edge.
    p.save();
    p.setClipRect(a.adjusted(-kRadius - 2, -kRadius - 2, kRadius + 2, kRadius + 2));
    QPainterPath curve;
    for (std::size_t i = 0; i < tf_.opacity.size(); ++i)
        i == 0 ? curve.moveTo(opacityPos(i)) : curve.lineTo(opacityPos(i));
    p.setPen(QPen(QColor(255, 210, 80), 2));
    p.drawPath(curve);
    for (std::size_t i = 0; i < tf_.opacity.size(); ++i) {
        p.setBrush(toQColor(tf_.colorAt(tf_.opacity[i].x)));
        const bool active = int(i) == dragOpacity_ || int(i) == selected_;
        p.setPen(QPen(active ? Qt::white : QColor(255, 210, 80), active ? 2.5 : 1.5));
        p.drawEllipse(opacityPos(i), kRadius, kRadius);
    }
    p.restore();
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
    drawAxes(p);
}

void TfCurveEditor::drawAxes(QPainter& p) const {
    // On the window's background, outside the plot: readable in any theme, never under the curve.
    const QRectF a = curveArea();
    const QColor text = palette().windowText().color();
    const QFontMetricsF metrics(font());
    p.setPen(text);
    for (double alpha : {0.0, 0.5, 1.0}) {
        const double y = a.bottom() - alpha * a.height();
        p.drawLine(QPointF(a.left() - 4, y), QPointF(a.left(), y));
        p.drawText(QRectF(0, y - 8, a.left() - 6, 16), Qt::AlignRight | Qt::AlignVCenter,
                   tickLabel(alpha));
    }
    for (double t : valueTicks()) {
        const double x = toPx(t);
        p.drawLine(QPointF(x, a.bottom()), QPointF(x, a.bottom() + 4));
        const QString label = tickLabel(t);
        const double w = metrics.horizontalAdvance(label) + 4;
        // Labels at the ends stay inside the widget.
        const double left = std::clamp(x - w / 2, 0.0, width() - w);
        p.drawText(QRectF(left, a.bottom() + 4, w, kAxis - 4), Qt::AlignCenter, label);
    }
    // The axes' titles and the readout share the strip above the plot, clear of the ticks.
    const QString opacityTitle = tr("opacity");
    const QString valueTitle = unit_.isEmpty() ? tr("value") : tr("value (%1)").arg(unit_);
    const double titleWidth = metrics.horizontalAdvance(opacityTitle) + 8;
    p.drawText(QRectF(4, 0, titleWidth, kTop), Qt::AlignLeft | Qt::AlignVCenter, opacityTitle);
    p.drawText(QRectF(a.left(), 0, a.width(), kTop), Qt::AlignRight | Qt::AlignVCenter, valueTitle);
    const double readoutLeft = std::max(a.left(), 4 + titleWidth + 8);
    p.drawText(QRectF(readoutLeft, 0, a.right() - readoutLeft, kTop),
               Qt::AlignLeft | Qt::AlignVCenter, readout_);
}

void TfCurveEditor::updateReadout(QPointF pos) {
    const QRectF a = curveArea();
    const QString unit = unit_.isEmpty() ? QString() : " " + unit_;
    if (const int hit = hitOpacity(pos); hit >= 0) {
        const OpacityPoint& o = tf_.opacity[hit];
        readout_ = tr("point %1: %2%3, opacity %4")
                       .arg(hit + 1)
                       .arg(o.x, 0, 'f', 1)
                       .arg(unit)
                       .arg(o.alpha, 0, 'f', 3);
    } else if (a.adjusted(0, -kRadius, 0, kRadius).contains(pos)) {
        const double value = toValue(pos.x());
        readout_ = tr("%1%2, opacity %3 (curve %4)")
                       .arg(value, 0, 'f', 1)
                       .arg(unit)
                       .arg(std::clamp((a.bottom() - pos.y()) / a.height(), 0.0, 1.0), 0, 'f', 3)
                       .arg(tf_.opacityAt(value), 0, 'f', 3);
    } else {
        readout_.clear();
    }
    update();
}

void TfCurveEditor::leaveEvent(QEvent*) {
    readout_.clear();
    update();
}

void TfCurveEditor::mousePressEvent(QMouseEvent* event) {
    const QPointF pos = event->position();
    before_ = tf_;
    if (event->button() == Qt::RightButton) {
        const int hit = hitOpacity(pos);
        const int hitC = hitColour(pos);
        if (hit >= 0 && tf_.opacity.size() > 1) {
            tf_.opacity.erase(tf_.opacity.begin() + hit);
            selected_ = -1;
            emit selectionChanged(selected_);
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
    if (dragOpacity_ >= 0 || curveArea().contains(pos)) selectPoint(dragOpacity_);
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
        updateReadout(pos);
        return;
    }
    updateReadout(pos);
    emit tfChanging(tf_);
    if (dragOpacity_ >= 0) emit selectionChanged(selected_);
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
        selected_ = int(tf_.opacity.insert(at, point) - tf_.opacity.begin());
    } else {
        return;
    }
    update();
    emit tfChanging(tf_);
    emit tfEdited(before_, tf_);
}

}  // namespace tfs::gui
