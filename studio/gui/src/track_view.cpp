#include "track_view.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "tfs/export/plot.h"
#include "timeline_model.h"
#include "undo_commands.h"

namespace tfs::gui {
namespace {

constexpr double kLabelWidth = 70;  // px of row names left of the axis
constexpr double kRight = 10;       // px right of the axis: the last tick's label fits
constexpr double kAxisHeight = 18;  // px of tick labels above the rows
constexpr double kRowHeight = 18;
constexpr double kReach = 6;  // px around a marker that still picks it

TrackKind kindOfRow(int row) {
    return row == TrackView::CameraRow     ? TrackKind::Camera
           : row == TrackView::ClippingRow ? TrackKind::Clipping
                                           : TrackKind::Captions;
}

int rowOf(TrackKind kind) {
    return kind == TrackKind::Camera     ? TrackView::CameraRow
           : kind == TrackKind::Clipping ? TrackView::ClippingRow
                                         : TrackView::CaptionRow;
}

QString trackName(int row) {
    const char* names[] = {"TF", "camera", "clipping", "caption"};
    return QCoreApplication::translate("tfs::gui", names[std::clamp(row, 0, 3)]);
}

}  // namespace

TrackView::TrackView(TimelineModel* timeline, QUndoStack* undo, QWidget* parent)
    : QWidget(parent), timeline_(timeline), undo_(undo) {
    setFocusPolicy(Qt::StrongFocus);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setToolTip(
        tr("Tracks on the animation's time axis. Click a key to select it, drag it to move it "
           "(a TF key moves to whole frames, the next key staying); Delete removes a camera, "
           "clipping or caption key, Ctrl+C / Ctrl+V copy it to the playhead; double-click a "
           "caption to edit it. Click elsewhere to move the playhead."));
    auto refresh = [this] {
        if (selRow_ >= 0 && selIndex_ >= count(selRow_)) {
            // The key went away (a merge, an undo): so does a drag of it.
            selRow_ = selIndex_ = -1;
            dragging_ = false;
        }
        if (!tfDrag()) updateWarp();
        update();
    };
    connect(timeline_, &TimelineModel::framesChanged, this, refresh);
    connect(timeline_, &TimelineModel::tracksChanged, this, refresh);
    connect(timeline_, &TimelineModel::keyframesChanged, this, refresh);
    connect(timeline_, &TimelineModel::segmentsChanged, this, refresh);
    connect(timeline_, &TimelineModel::durationsChanged, this, refresh);
}

QSize TrackView::sizeHint() const { return {400, int(kAxisHeight + int(kRows) * kRowHeight + 4)}; }
QSize TrackView::minimumSizeHint() const { return {200, sizeHint().height()}; }

void TrackView::setPlayhead(double seconds) {
    playhead_ = std::clamp(seconds, 0.0, std::max(0.0, timeline_->end()));
    update();
}

void TrackView::select(int row, int index) {
    selRow_ = index >= 0 && row >= 0 && row < kRows && index < count(row) ? row : -1;
    selIndex_ = selRow_ >= 0 ? index : -1;
    if (selRow_ == TfRow) emit keyframeSelected(selIndex_);
    update();
}

// An empty timeline still shows a readable second.
double TrackView::span() const {
    // A TF key's drag changes the end; the axis holds still under the mouse until the release.
    if (tfDrag()) return dragSpan_;
    return timeline_->end() > 1e-6 ? timeline_->end() : 1.0;
}

double TrackView::xOf(double seconds) const {
    const double w = std::max(1.0, width() - kLabelWidth - kRight);
    return kLabelWidth + shown(seconds) / span() * w;
}

double TrackView::timeAt(double x) const {
    const double w = std::max(1.0, width() - kLabelWidth - kRight);
    return unshown((x - kLabelWidth) / w * span());
}

void TrackView::updateWarp() {
    storyEdges_.clear();
    shownEdges_.clear();
    const auto& frames = timeline_->frames();
    if (timeline_->fisheyeDistortion() <= 0 || frames.empty()) return;
    const std::vector<double> d = timeline_->displayDurations();
    const double end = timeline_->end();
    double total = 0;
    for (double x : d) total += x;
    if (d.size() != frames.size() || !(total > 0) || frames[0].time != 0.0) return;
    std::vector<double> story, shownAt;
    double sum = 0;
    for (std::size_t j = 0; j < frames.size(); ++j) {
        story.push_back(frames[j].time);
        shownAt.push_back(sum / total * end);  // the ruler's proportions on the axis's span
        sum += d[j];
    }
    story.push_back(end);
    shownAt.push_back(end);
    // Frames of an older timeline (starts out of order or past the end) warp nothing.
    for (std::size_t j = 0; j + 1 < story.size(); ++j)
        if (!(story[j + 1] > story[j]) || !(shownAt[j + 1] > shownAt[j])) return;
    storyEdges_ = std::move(story);
    shownEdges_ = std::move(shownAt);
}

namespace {

// Piecewise linear through (from[j], to[j]); the end pieces extend.
double through(const std::vector<double>& from, const std::vector<double>& to, double v) {
    if (from.size() < 2) return v;
    const auto it = std::upper_bound(from.begin() + 1, from.end() - 1, v);
    const std::size_t j = std::size_t(it - from.begin()) - 1;
    return to[j] + (v - from[j]) / (from[j + 1] - from[j]) * (to[j + 1] - to[j]);
}

}  // namespace

double TrackView::shown(double seconds) const { return through(storyEdges_, shownEdges_, seconds); }

double TrackView::unshown(double videoSeconds) const {
    return through(shownEdges_, storyEdges_, videoSeconds);
}

QRectF TrackView::rowRect(int row) const {
    return {0, kAxisHeight + row * kRowHeight, double(width()), kRowHeight};
}

int TrackView::count(int row) const {
    if (row == TfRow) return int(timeline_->keyframes().size());
    return keyCount(timeline_->tracks(), kindOfRow(row));
}

double TrackView::time(int row, int index) const {
    if (row == TfRow) return timeline_->keyTimes().at(index);
    return keyTime(timeline_->tracks(), kindOfRow(row), index);
}

QPointF TrackView::keyPoint(int row, int index) const {
    return {xOf(time(row, index)), rowRect(row).center().y()};
}

std::pair<int, int> TrackView::keyNear(const QPointF& point) const {
    for (int row = 0; row < kRows; ++row) {
        if (!rowRect(row).contains(point)) continue;
        int best = -1;
        double bestDistance = kReach;
        for (int i = 0; i < count(row); ++i) {
            const double d = std::abs(keyPoint(row, i).x() - point.x());
            if (d <= bestDistance) best = i, bestDistance = d;
        }
        return {best >= 0 ? row : -1, best};
    }
    return {-1, -1};
}

void TrackView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(36, 36, 42));
    const QFontMetricsF metrics(font());
    // Ticks at round seconds (the plots' rule), each labelled.
    p.setPen(QColor(200, 200, 210));
    const int wanted = std::max(2, int((width() - kLabelWidth) / 70));
    for (double t : video::niceTicks(0.0, span(), wanted)) {
        if (t < -1e-9 || t > span() + 1e-9) continue;
        const double x = xOf(t);
        p.setPen(QColor(70, 70, 80));
        p.drawLine(QPointF(x, kAxisHeight - 3), QPointF(x, height()));
        p.setPen(QColor(200, 200, 210));
        const QString text = tr("%1 s").arg(t, 0, 'g', 4);
        const double w = metrics.horizontalAdvance(text);
        p.drawText(
            QPointF(std::clamp(x - w / 2, kLabelWidth - 4, width() - w - 1), kAxisHeight - 5),
            text);
    }
    const QString names[kRows] = {tr("TF"), tr("Camera"), tr("Clipping"), tr("Captions")};
    const QColor colours[kRows] = {QColor(240, 160, 40), QColor(90, 170, 230),
                                   QColor(120, 210, 120), QColor(220, 130, 200)};
    for (int row = 0; row < kRows; ++row) {
        const QRectF r = rowRect(row);
        p.setPen(QColor(60, 60, 70));
        p.drawLine(QPointF(kLabelWidth, r.center().y()), QPointF(width() - kRight, r.center().y()));
        p.setPen(QColor(200, 200, 210));
        p.drawText(QRectF(4, r.top(), kLabelWidth - 8, r.height()), Qt::AlignVCenter, names[row]);
        if (row == CaptionRow) paintCaptions(p, r, colours[row]);
        for (int i = 0; i < count(row); ++i) {
            const QPointF c = keyPoint(row, i);
            const bool selected = row == selRow_ && i == selIndex_;
            QPolygonF diamond;
            const double s = selected ? 6 : 5;
            diamond << QPointF(c.x(), c.y() - s) << QPointF(c.x() + s, c.y())
                    << QPointF(c.x(), c.y() + s) << QPointF(c.x() - s, c.y());
            p.setPen(QPen(selected ? Qt::white : QColor(20, 20, 24), selected ? 2 : 1));
            p.setBrush(colours[row]);
            p.drawPolygon(diamond);
        }
    }
    p.setPen(QPen(QColor(255, 80, 60), 1.5));
    const double x = xOf(playhead_);
    p.drawLine(QPointF(x, 2), QPointF(x, height()));
}

void TrackView::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const auto [row, index] = keyNear(event->position());
    if (row < 0) {
        // Off the keys: nothing stays selected (Caption... then adds rather than edits).
        select(-1, -1);
        setPlayhead(timeAt(event->position().x()));
        emit playheadMoved(playhead_);
        return;
    }
    select(row, index);
    // The first TF key stays at 0.
    if (row != TfRow || index > 0) {
        dragSpan_ = span();  // before dragging_: span() holds it from then on
        dragging_ = true;
        pressX_ = event->position().x();
        travelled_ = false;
        dragStart_ = timeline_->tracks();
        dragSegments_ = timeline_->segments();
        dragStarts_ = timeline_->segmentStarts();
    }
}

void TrackView::mouseMoveEvent(QMouseEvent* event) {
    if (!dragging_ || selRow_ < 0) return;
    // A click is no move: the key keeps its exact time until the mouse really travels.
    travelled_ = travelled_ ||
                 std::abs(event->position().x() - pressX_) >= QApplication::startDragDistance();
    if (!travelled_) return;
    if (selRow_ == TfRow) {
        timeline_->setSegments(moveTfKey(dragSegments_, dragStarts_, timeline_->fps(), selIndex_,
                                         timeAt(event->position().x())));
        return;
    }
    timeline::Tracks tracks = dragStart_;
    moveKey(tracks, kindOfRow(selRow_), selIndex_, timeAt(event->position().x()), timeline_->end());
    timeline_->setTracks(tracks);
}

void TrackView::mouseReleaseEvent(QMouseEvent* event) {
    if (!dragging_ || selRow_ < 0) {
        dragging_ = false;
        return;
    }
    mouseMoveEvent(event);
    dragging_ = false;
    if (selRow_ == TfRow) {
        updateWarp();
        update();
        const auto frameCounts = [](const std::vector<timeline::Segment>& segments) {
            std::vector<int> frames;
            for (const auto& s : segments) frames.push_back(s.frames);
            return frames;
        };
        const std::vector<int> before = frameCounts(dragSegments_);
        const std::vector<int> after = frameCounts(timeline_->segments());
        if (after == before) return;
        undo_->push(new SetSegmentFramesCommand(
            timeline_, before, after,
            tr("Move TF key %1 to %2 s")
                .arg(QString::number(selIndex_ + 1),
                     QString::number(time(selRow_, selIndex_), 'f', 2))));
        return;
    }
    const double before = keyTime(dragStart_, kindOfRow(selRow_), selIndex_);
    const double after = time(selRow_, selIndex_);
    if (after == before) return;
    undo_->push(new SetTracksCommand(
        timeline_, dragStart_, timeline_->tracks(),
        tr("Move %1 key to %2 s").arg(trackName(selRow_)).arg(after, 0, 'f', 2)));
}

void TrackView::paintCaptions(QPainter& p, const QRectF& row, const QColor& colour) const {
    // Each caption as the span it shows for, with its text from its key up to the next one.
    const auto& captions = timeline_->tracks().captions;
    const QFontMetricsF metrics(font());
    const double right = width() - kRight;
    for (std::size_t i = 0; i < captions.size(); ++i) {
        const double x0 = xOf(captions[i].time);
        const double x1 = std::min(right, xOf(captions[i].time + captions[i].duration));
        QColor fill = colour;
        fill.setAlpha(90);
        p.fillRect(QRectF(x0, row.center().y() - 3, std::max(0.0, x1 - x0), 6), fill);
        const double end = i + 1 < captions.size() ? xOf(captions[i + 1].time) - 8 : right;
        const double room = end - (x0 + 9);
        if (room < 12) continue;
        p.setPen(QColor(230, 230, 235));
        p.drawText(
            QRectF(x0 + 9, row.top(), room, row.height()), Qt::AlignVCenter | Qt::AlignLeft,
            metrics.elidedText(QString::fromStdString(captions[i].text), Qt::ElideRight, room));
    }
}

void TrackView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const auto [row, index] = keyNear(event->position());
    if (row == CaptionRow) emit captionActivated(index);
}

void TrackView::keyPressEvent(QKeyEvent* event) {
    if (event->matches(QKeySequence::Delete) || event->key() == Qt::Key_Backspace)
        deleteSelected();
    else if (event->matches(QKeySequence::Copy))
        copySelected();
    else if (event->matches(QKeySequence::Paste))
        paste();
    else
        QWidget::keyPressEvent(event);
}

void TrackView::deleteSelected() {
    if (selRow_ <= TfRow || selIndex_ < 0) return;
    timeline::Tracks after = timeline_->tracks();
    removeKey(after, kindOfRow(selRow_), selIndex_);
    const QString text = tr("Delete %1 key at %2 s")
                             .arg(trackName(selRow_))
                             .arg(time(selRow_, selIndex_), 0, 'f', 2);
    selRow_ = selIndex_ = -1;
    undo_->push(new SetTracksCommand(timeline_, timeline_->tracks(), after, text));
}

void TrackView::copySelected() {
    if (selRow_ <= TfRow || selIndex_ < 0) return;
    clipboard_ = keyAt(timeline_->tracks(), kindOfRow(selRow_), selIndex_);
}

void TrackView::paste() {
    if (!clipboard_) return;
    timeline::Tracks after = timeline_->tracks();
    std::string why;
    const int index = insertKey(after, *clipboard_, playhead_, timeline_->end(), false, why);
    if (index < 0) {
        emit error(tr("Cannot paste the key at %1 s: %2")
                       .arg(playhead_, 0, 'f', 2)
                       .arg(QString::fromStdString(why)));
        return;
    }
    const int row = rowOf(kindOf(*clipboard_));
    undo_->push(new SetTracksCommand(
        timeline_, timeline_->tracks(), after,
        tr("Paste %1 key at %2 s").arg(trackName(row)).arg(playhead_, 0, 'f', 2)));
    select(row, index);
}

}  // namespace tfs::gui
