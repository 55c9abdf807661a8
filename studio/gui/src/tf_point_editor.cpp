#include "tf_point_editor.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>

#include "tf_curve_editor.h"

namespace tfs::gui {
namespace {

constexpr double kValueLimit = 1e6;  // beyond any CT or MR value, short enough for the box

QDoubleSpinBox* valueSpin(QWidget* parent) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(-kValueLimit, kValueLimit);
    box->setDecimals(1);
    // A typed number applies on Enter or leaving the box, not at every digit.
    box->setKeyboardTracking(false);
    return box;
}

}  // namespace

TfPointEditor::TfPointEditor(TfCurveEditor* editor, QWidget* parent)
    : QWidget(parent),
      editor_(editor),
      value_(valueSpin(this)),
      opacity_(new QDoubleSpinBox(this)),
      low_(valueSpin(this)),
      high_(valueSpin(this)),
      level_(new QLabel(this)),
      fit_(new QPushButton(tr("Fit data"), this)) {
    value_->setObjectName("point-value");
    opacity_->setObjectName("point-opacity");
    low_->setObjectName("window-low");
    high_->setObjectName("window-high");
    opacity_->setRange(0.0, 1.0);
    opacity_->setDecimals(3);
    opacity_->setSingleStep(0.01);
    opacity_->setKeyboardTracking(false);
    value_->setToolTip(tr("The selected point's value (click a point to select it)"));
    opacity_->setToolTip(tr("The selected point's opacity, 0..1"));
    low_->setToolTip(tr("Lowest value shown (the window's lower end)"));
    high_->setToolTip(tr("Highest value shown (the window's upper end)"));
    fit_->setToolTip(tr("Show the data's whole range"));
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(new QLabel(tr("Point value"), this), 0, 0);
    grid->addWidget(value_, 0, 1);
    grid->addWidget(new QLabel(tr("opacity"), this), 0, 2);
    grid->addWidget(opacity_, 0, 3);
    grid->addWidget(new QLabel(tr("Window from"), this), 1, 0);
    grid->addWidget(low_, 1, 1);
    grid->addWidget(new QLabel(tr("to"), this), 1, 2);
    grid->addWidget(high_, 1, 3);
    grid->addWidget(fit_, 2, 1);
    grid->addWidget(level_, 2, 3);
    grid->setColumnStretch(4, 1);

    connect(editor_, &TfCurveEditor::selectionChanged, this, &TfPointEditor::syncPoint);
    connect(editor_, &TfCurveEditor::rangeChanged, this, &TfPointEditor::syncWindow);
    connect(value_, &QDoubleSpinBox::valueChanged, this, &TfPointEditor::applyPoint);
    connect(opacity_, &QDoubleSpinBox::valueChanged, this, &TfPointEditor::applyPoint);
    const auto applyWindow = [this] {
        if (high_->value() > low_->value())
            editor_->setRange(low_->value(), high_->value());
        else
            syncWindow();  // an empty window is refused: back to the one shown
    };
    connect(low_, &QDoubleSpinBox::valueChanged, this, applyWindow);
    connect(high_, &QDoubleSpinBox::valueChanged, this, applyWindow);
    connect(fit_, &QPushButton::clicked, editor_, &TfCurveEditor::fitRange);
    syncPoint();
    syncWindow();
}

void TfPointEditor::syncPoint() {
    const int i = editor_->selectedPoint();
    const bool any = i >= 0;
    value_->setEnabled(any);
    opacity_->setEnabled(any);
    const QString unit = editor_->unit().isEmpty() ? QString() : " " + editor_->unit();
    const QSignalBlocker b1(value_), b2(opacity_);
    value_->setSuffix(unit);
    if (!any) {
        value_->clear();
        opacity_->clear();
        return;
    }
    value_->setValue(editor_->tf().opacity[i].x);
    opacity_->setValue(editor_->tf().opacity[i].alpha);
}

void TfPointEditor::syncWindow() {
    const QSignalBlocker b1(low_), b2(high_);
    const QString unit = editor_->unit().isEmpty() ? QString() : " " + editor_->unit();
    low_->setSuffix(unit);
    high_->setSuffix(unit);
    low_->setValue(editor_->rangeLow());
    high_->setValue(editor_->rangeHigh());
    const double lo = editor_->rangeLow(), hi = editor_->rangeHigh();
    level_->setText(tr("W %1 / L %2").arg(hi - lo, 0, 'f', 0).arg((hi + lo) / 2, 0, 'f', 0));
}

void TfPointEditor::applyPoint() {
    const int i = editor_->selectedPoint();
    if (i < 0) return;
    editor_->setPoint(i, value_->value(), opacity_->value());
}

}  // namespace tfs::gui
