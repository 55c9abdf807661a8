#include "segment_table.h"

#include <QComboBox>
#include <QHeaderView>
#include <QSpinBox>

#include "method_names.h"

namespace tfs::gui {
namespace {

constexpr timeline::TweenMethod kMethods[] = {timeline::TweenMethod::Linear,
                                              timeline::TweenMethod::OptimalTransport,
                                              timeline::TweenMethod::Similarity};
constexpr timeline::Easing kEasings[] = {timeline::Easing::Linear, timeline::Easing::Smoothstep,
                                         timeline::Easing::EaseIn, timeline::Easing::EaseOut};

void select(QComboBox* box, int value) {
    const QSignalBlocker block(box);
    box->setCurrentIndex(box->findData(value));
}

}  // namespace

SegmentTable::SegmentTable(QWidget* parent) : QTableWidget(0, 4, parent) {
    setHorizontalHeaderLabels({tr("Segment"), tr("Method"), tr("Frames"), tr("Easing")});
    // Columns share the width the table gets (no title behind a horizontal scroll bar), and the
    // table asks for at least the room of every title.
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->hide();
    int titles = 2 * frameWidth();
    for (int c = 0; c < columnCount(); ++c) titles += horizontalHeader()->sectionSizeHint(c);
    setMinimumWidth(titles);
}

void SegmentTable::addRow(int row) {
    setItem(row, SegmentColumn, new QTableWidgetItem(tr("%1 → %2").arg(row + 1).arg(row + 2)));
    auto* method = new QComboBox(this);
    // The item data is the enum value, so the order of the items is free.
    for (timeline::TweenMethod m : kMethods) method->addItem(methodName(m), static_cast<int>(m));
    auto* frames = new QSpinBox(this);
    frames->setRange(1, timeline::kMaxSegmentFrames);  // the project file's bound
    auto* easing = new QComboBox(this);
    for (timeline::Easing e : kEasings)
        easing->addItem(QString::fromLatin1(timeline::toString(e)), static_cast<int>(e));
    auto edited = [this, row] { emit segmentEdited(row, segment(row)); };
    connect(method, &QComboBox::currentIndexChanged, this, edited);
    connect(frames, &QSpinBox::valueChanged, this, edited);
    connect(easing, &QComboBox::currentIndexChanged, this, edited);
    setCellWidget(row, MethodColumn, method);
    setCellWidget(row, FramesColumn, frames);
    setCellWidget(row, EasingColumn, easing);
}

void SegmentTable::setSegments(const std::vector<timeline::Segment>& segments) {
    const int rows = int(segments.size());
    if (rows != rowCount()) {
        const int before = rowCount();
        setRowCount(rows);
        for (int r = before; r < rows; ++r) addRow(r);
    }
    for (int r = 0; r < rows; ++r) {
        select(qobject_cast<QComboBox*>(cellWidget(r, MethodColumn)),
               static_cast<int>(segments[r].method));
        auto* frames = qobject_cast<QSpinBox*>(cellWidget(r, FramesColumn));
        const QSignalBlocker block(frames);
        frames->setValue(segments[r].frames);
        select(qobject_cast<QComboBox*>(cellWidget(r, EasingColumn)),
               static_cast<int>(segments[r].easing));
    }
}

timeline::Segment SegmentTable::segment(int row) const {
    timeline::Segment s;
    auto* method = qobject_cast<QComboBox*>(cellWidget(row, MethodColumn));
    auto* frames = qobject_cast<QSpinBox*>(cellWidget(row, FramesColumn));
    auto* easing = qobject_cast<QComboBox*>(cellWidget(row, EasingColumn));
    if (!method || !frames || !easing) return s;
    s.method = static_cast<timeline::TweenMethod>(method->currentData().toInt());
    s.frames = frames->value();
    s.easing = static_cast<timeline::Easing>(easing->currentData().toInt());
    return s;
}

}  // namespace tfs::gui
