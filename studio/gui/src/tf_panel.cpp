#include "tf_panel.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "file_folders.h"
#include "histogram_2d.h"
#include "history_labels.h"
#include "preset_chooser.h"
#include "qt_image.h"
#include "render_controller.h"
#include "studio_model.h"
#include "tf_curve_editor.h"
#include "tf_point_editor.h"
#include "tf_widget_editor.h"
#include "tfs/io/volume_io.h"
#include "tfs/tf/presets.h"
#include "tfs/tf/tf_io.h"
#include "undo_commands.h"
#include "viewport_widget.h"
#include "worker_priority.h"

namespace tfs::gui {

TfPanel::TfPanel(StudioModel* model, RenderController* renders, QWidget* parent)
    : QWidget(parent),
      model_(model),
      editor_(new TfCurveEditor(this)),
      widgets_(new TfWidgetEditor(this)),
      pages_(new QStackedWidget(this)),
      points_(new TfPointEditor(editor_, this)),
      view_(new ViewportWidget(this)),
      note_(new QLabel(this)) {
    auto* importButton = new QPushButton(tr("Import preset..."), this);
    auto* exportButton = new QPushButton(tr("Export preset..."), this);
    auto* toSource = new QPushButton(tr("Add target as source"), this);
    note_->setWordWrap(true);
    pages_->addWidget(editor_);
    pages_->addWidget(widgets_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(importButton);
    buttons->addWidget(exportButton);
    buttons->addWidget(toSource);
    buttons->addStretch(1);
    auto* left = new QVBoxLayout;
    left->addWidget(new QLabel(tr("<b>Target TF</b>"), this));
    left->addWidget(pages_, 1);
    left->addWidget(points_);
    left->addWidget(note_);
    auto* presets = new QHBoxLayout;
    presets->addWidget(new QLabel(tr("Preset"), this));
    presets->addWidget(new PresetChooser(model_, this));
    presets->addStretch(1);
    left->addLayout(presets);
    left->addLayout(buttons);
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(left, 3);
    layout->addWidget(view_, 2);

    connect(importButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Import TF preset"), dialogFolder(), tr("ParaView presets (*.json)"));
        rememberFolder(path);
        if (!path.isEmpty()) importPreset(path);
    });
    connect(exportButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export TF preset"), dialogFolder(), tr("ParaView presets (*.json)"));
        rememberFolder(path);
        if (!path.isEmpty()) exportPreset(path);
    });
    connect(toSource, &QPushButton::clicked, this, [this] {
        if (model_->targetTf()) model_->addSource(*model_->targetTf(), tr("target"));
    });
    // While dragging the curve the target changes without undo; the release records one step.
    connect(editor_, &TfCurveEditor::tfChanging, this,
            [this](const TransferFunction1D& tf) { model_->setTargetTf(tf); });
    connect(editor_, &TfCurveEditor::tfEdited, this,
            [this](const TransferFunction1D& before, const TransferFunction1D& after) {
                const QString what = describeCurveChange(before, after, editor_->unit());
                model_->undoStack()->push(new SetTargetTfCommand(model_, before, after, what));
                model_->addHistory(after, what);
            });
    connect(widgets_, &TfWidgetEditor::tfChanging, this,
            [this](const TransferFunction2D& tf) { model_->setTargetTf(tf); });
    connect(widgets_, &TfWidgetEditor::tfEdited, this,
            [this](const TransferFunction2D& before, const TransferFunction2D& after) {
                const QString what = describeWidgetChange(before, after);
                model_->undoStack()->push(new SetTargetTfCommand(model_, before, after, what));
                model_->addHistory(after, what);
            });
    connect(model_, &StudioModel::targetChanged, this, &TfPanel::syncFromModel);
    connect(model_, &StudioModel::volumeChanged, this, &TfPanel::loadHistogram);
    connect(renders, &RenderController::viewportRendered, view_, &ViewportWidget::setImage);
    connect(view_, &ViewportWidget::cameraEdited, renders,
            [renders](const Camera& c, bool interactive) { renders->setCamera(c, interactive); });
    connectCameraMoves(view_, model_, renders);
    connect(model_, &StudioModel::cameraChanged, this,
            [this] { view_->setCamera(model_->camera()); });
    view_->setCamera(model_->camera());
}

void TfPanel::syncFromModel() {
    const auto& tf = model_->targetTf();
    if (!tf) return;
    if (const auto* one = std::get_if<TransferFunction1D>(&*tf)) {
        pages_->setCurrentWidget(editor_);
        points_->show();
        editor_->setTf(*one);
        note_->setText(
            tr("Opacity over the log histogram. Drag points to move them, "
               "double-click to add, right-click to delete. Double-click a colour "
               "stop to pick its colour."));
    } else {
        pages_->setCurrentWidget(widgets_);
        points_->hide();
        widgets_->setTf(std::get<TransferFunction2D>(*tf));
        note_->setText(
            tr("Triangle widgets over data value x gradient magnitude. Drag the apex "
               "to move a widget, the square to size it; double-click to add, "
               "right-click to delete."));
    }
}

void TfPanel::loadHistogram() {
    auto volume = model_->volume();
    if (!volume) return;
    widgets_->setRange(volume->valueMin(), volume->valueMax(), volume->gradientMax());
    // Hounsfield units where the volume is CT (by the rule that picks its default preset).
    editor_->setUnit(defaultPresetName(volume->volume()).rfind("ct", 0) == 0 ? tr("HU")
                                                                             : QString());
    auto* watcher = new QFutureWatcher<VolumeInfo>(this);
    connect(watcher, &QFutureWatcher<VolumeInfo>::finished, this, [this, watcher] {
        const VolumeInfo info = watcher->result();
        watcher->deleteLater();
        editor_->setHistogram(info.histogram, info.minValue, info.maxValue);
    });
    watcher->setFuture(QtConcurrent::run(backgroundPool(), [volume] {
        lowerThreadPriority();
        return describe(volume->volume(), 256);
    }));
    // The 2D histogram once per volume, off the GUI thread; a newer volume's wins.
    auto* image = new QFutureWatcher<QImage>(this);
    connect(image, &QFutureWatcher<QImage>::finished, this, [this, image, volume] {
        image->deleteLater();
        if (model_->volume() == volume) widgets_->setHistogram(image->result());
    });
    image->setFuture(QtConcurrent::run(backgroundPool(), [volume] {
        lowerThreadPriority();
        return histogramImage(valueGradientHistogram(
            *volume, volume->valueMin(), volume->valueMax(), volume->gradientMax(), 256, 128));
    }));
}

bool TfPanel::importPreset(const QString& path) {
    try {
        const TransferFunction tf = loadTransferFunction(path.toStdString());
        model_->changeTargetTf(tf, tr("Import %1").arg(QFileInfo(path).completeBaseName()));
        return true;
    } catch (const std::exception& e) {
        emit model_->error(QString::fromStdString(e.what()));
        return false;
    }
}

bool TfPanel::exportPreset(const QString& path) {
    if (!model_->targetTf()) return false;
    try {
        saveTransferFunction(path.toStdString(), *model_->targetTf());
        emit model_->info(tr("Wrote %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        emit model_->error(QString::fromStdString(e.what()));
        return false;
    }
}

}  // namespace tfs::gui
