#include "vote_table.h"

#include <QDoubleSpinBox>
#include <QHeaderView>

namespace tfs::gui {

VoteTable::VoteTable(QWidget* parent) : QTableWidget(0, 2, parent) {
    setHorizontalHeaderLabels({tr("Keyframe"), tr("Vote")});
    horizontalHeader()->setStretchLastSection(true);
    verticalHeader()->hide();
    setToolTip(
        tr("Votes of the selected keyframes in the LOD merge (1: keep its features, "
           "0: leave them out)"));
}

void VoteTable::setRows(const std::vector<int>& keyframes, const QStringList& labels) {
    setRowCount(int(keyframes.size()));
    for (int r = 0; r < int(keyframes.size()); ++r) {
        const int key = keyframes[r];
        auto* item = new QTableWidgetItem(r < labels.size() ? labels[r] : QString::number(key + 1));
        item->setFlags(Qt::ItemIsEnabled);
        setItem(r, 0, item);
        auto* box = new QDoubleSpinBox(this);
        box->setRange(0, 1);
        box->setSingleStep(0.1);
        box->setDecimals(2);
        box->setValue(vote(key));
        connect(box, &QDoubleSpinBox::valueChanged, this,
                [this, key](double v) { votes_[key] = v; });
        setCellWidget(r, 1, box);
    }
}

void VoteTable::reset() {
    votes_.clear();
    setRowCount(0);
}

double VoteTable::vote(int keyframe) const {
    const auto it = votes_.find(keyframe);
    return it == votes_.end() ? 1.0 : it->second;
}

QDoubleSpinBox* VoteTable::spinBox(int row) const {
    return qobject_cast<QDoubleSpinBox*>(cellWidget(row, 1));
}

}  // namespace tfs::gui
