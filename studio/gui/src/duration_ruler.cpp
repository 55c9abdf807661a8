#include "duration_ruler.h"

#include <QMouseEvent>
#include <QPainter>
#include <cmath>
#include <numeric>

namespace tfs::gui {
namespace {

constexpr double kEdgeReach = 4.0;  // px either side of a keyframe cell's right edge

}  // namespace

DurationRuler::DurationRuler(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(30);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setMouseTracking(true);
    setToolTip(
        tr("Display time of each frame (keyframes in orange; the fisheye widens the "
           "frames near its focus). Drag a keyframe's right edge to change its hold."));
}

void DurationRuler::setFrames(std::vector<double> durations, std::vector<int> keyOf) {
    durations_ = std::move(durations);
    keyOf_ = std::move(keyOf);
    update();
}

void DurationRuler::setCurrent(int frame) {
    current_ = frame;
    update();
}

std::vector<double> DurationRuler::edges() const {
    const double total = std::accumulate(durations_.begin(), durations_.end(), 0.0);
    std::vector<double> x{2.0};
    const double span = width() - 4.0;
    for (double d : durations_) x.push_back(x.back() + (total > 0 ? d / total * span : 0));
    return x;
}

QRectF DurationRuler::cellRect(int frame) const {
    if (frame < 0 || frame >= int(durations_.size())) return {};
    const std::vector<double> x = edges();
    return {x[frame], 4, x[frame + 1] - x[frame], double(height() - 18)};
}

int DurationRuler::keyEdgeAt(double px) const {
    const std::vector<double> x = edges();
    for (std::size_t j = 0; j < durations_.size(); ++j)
        if (j < keyOf_.size() && keyOf_[j] >= 0 && std::abs(px - x[j + 1]) <= kEdgeReach)
            return keyOf_[j];
    return -1;
}

void DurationRuler::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(36, 36, 42));
    if (durations_.empty()) return;
    const std::vector<double> x = edges();
    const double total = std::accumulate(durations_.begin(), durations_.end(), 0.0);
    for (std::size_t j = 0; j < durations_.size(); ++j) {
        const QRectF cell = cellRect(int(j));
        const bool key = j < keyOf_.size() && keyOf_[j] >= 0;
        p.fillRect(cell.adjusted(0.5, 0, -0.5, 0),
                   key ? QColor(240, 160, 40) : QColor(90, 140, 210));
        if (key && keyOf_[j] == dragKey_)
            p.fillRect(QRectF(x[j + 1] - 2, 4, 3, cell.height()), Qt::white);
        if (int(j) == current_) {
            p.setPen(QPen(Qt::white, 2));
            p.drawRect(cell);
        }
    }
    p.setPen(QColor(200, 200, 210));
    p.drawText(QRectF(2, height() - 14, width() - 4, 14), Qt::AlignRight,
               tr("%1 s").arg(total, 0, 'f', 2));
    p.drawText(QRectF(2, height() - 14, width() - 4, 14), Qt::AlignLeft, tr("0 s"));
}

void DurationRuler::mousePressEvent(QMouseEvent* event) {
    const double px = event->position().x();
    if (event->button() == Qt::LeftButton) {
        dragKey_ = keyEdgeAt(px);
        if (dragKey_ >= 0) {
            const double total = std::accumulate(durations_.begin(), durations_.end(), 0.0);
            pressX_ = px;
            secondsPerPx_ = total / std::max(1.0, width() - 4.0);
            emit retimeStarted(dragKey_);
            update();
            return;
        }
    }
    const std::vector<double> x = edges();
    for (std::size_t j = 0; j + 1 < x.size(); ++j)
        if (px >= x[j] && px < x[j + 1]) {
            emit frameClicked(int(j));
            return;
        }
}

void DurationRuler::mouseMoveEvent(QMouseEvent* event) {
    const double px = event->position().x();
    if (dragKey_ < 0) {
        setCursor(keyEdgeAt(px) >= 0 ? Qt::SizeHorCursor : Qt::ArrowCursor);
        return;
    }
    emit retiming(dragKey_, (px - pressX_) * secondsPerPx_);
}

void DurationRuler::mouseReleaseEvent(QMouseEvent* event) {
    if (dragKey_ < 0) return;
    const int key = dragKey_;
    emit retiming(key, (event->position().x() - pressX_) * secondsPerPx_);
    dragKey_ = -1;
    update();
    emit retimeFinished(key);
}

}  // namespace tfs::gui
