#include "duration_ruler.h"

#include <QMouseEvent>
#include <QPainter>
#include <numeric>

namespace tfs::gui {

DurationRuler::DurationRuler(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(30);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setToolTip(
        tr("Display time of each frame (keyframes in orange; the fisheye widens the "
           "frames near its focus)"));
}

void DurationRuler::setFrames(std::vector<double> durations, std::vector<bool> keyframes) {
    durations_ = std::move(durations);
    keyframes_ = std::move(keyframes);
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

void DurationRuler::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(36, 36, 42));
    if (durations_.empty()) return;
    const std::vector<double> x = edges();
    const double total = std::accumulate(durations_.begin(), durations_.end(), 0.0);
    for (std::size_t j = 0; j < durations_.size(); ++j) {
        const QRectF cell(x[j], 4, x[j + 1] - x[j], height() - 18);
        const bool key = j < keyframes_.size() && keyframes_[j];
        p.fillRect(cell.adjusted(0.5, 0, -0.5, 0),
                   key ? QColor(240, 160, 40) : QColor(90, 140, 210));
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
    const std::vector<double> x = edges();
    for (std::size_t j = 0; j + 1 < x.size(); ++j)
        if (event->position().x() >= x[j] && event->position().x() < x[j + 1]) {
            emit frameClicked(int(j));
            return;
        }
}

}  // namespace tfs::gui
