#include "export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>
#include <QtConcurrent>

#include "event_wait.h"
#include "file_folders.h"
#include "studio_model.h"
#include "tfs/core/error.h"
#include "tfs/core/frame_sizes.h"
#include "tfs/export/pipeline.h"
#include "tfs/render/renderer.h"
#include "tfs/timeline/durations.h"
#include "timeline_model.h"
#include "worker_priority.h"

namespace tfs::gui {

ExportDialog::ExportDialog(StudioModel* studio, TimelineModel* timeline, QWidget* parent)
    : QDialog(parent),
      studio_(studio),
      timeline_(timeline),
      path_(new QLineEdit(this)),
      codec_(new QComboBox(this)),
      sizePreset_(new QComboBox(this)),
      width_(new QSpinBox(this)),
      height_(new QSpinBox(this)),
      fps_(new QDoubleSpinBox(this)),
      crf_(new QSpinBox(this)),
      captions_(new QCheckBox(tr("Captions"), this)),
      bar_(new QCheckBox(tr("Progress bar"), this)),
      letters_(new QCheckBox(tr("Orientation letters (A/P/L/R/S/I)"), this)),
      scaleBar_(new QCheckBox(tr("Scale bar in mm (orthographic views)"), this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)),
      export_(new QPushButton(tr("Export"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      still_(new QPushButton(tr("Save still (PNG)..."), this)) {
    setWindowTitle(tr("Export video"));
    setMinimumWidth(440);
    codec_->addItems({"h264", "h265", "vp9", "prores", "gif", "png"});
    // The named sizes frame the volume to the height and pad the sides with the background.
    for (const FrameSize& f : frameSizes())
        sizePreset_->addItem(QString::fromStdString(f.name + " - " + f.description),
                             QString::fromStdString(f.name));
    sizePreset_->addItem(tr("Custom"), QString());
    sizePreset_->setObjectName("size-preset");
    for (QSpinBox* box : {width_, height_}) {
        box->setRange(16, 8192);
        box->setSuffix(tr(" px"));
        box->setValue(timeline_->frameSize());
    }
    width_->setObjectName("size-width");
    height_->setObjectName("size-height");
    fps_->setRange(1, 240);  // as a project's and the command line's --fps
    fps_->setValue(timeline_->fps());
    crf_->setRange(0, 51);
    crf_->setValue(18);
    crf_->setToolTip(tr("Quality (CRF) for h264, h265 and vp9: lower is better"));
    captions_->setChecked(true);
    auto* browse = new QToolButton(this);
    browse->setText(QStringLiteral("..."));
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(path_, 1);
    pathRow->addWidget(browse);
    auto* form = new QFormLayout;
    form->addRow(tr("File"), pathRow);
    form->addRow(tr("Codec"), codec_);
    auto* sizeRow = new QHBoxLayout;
    sizeRow->addWidget(sizePreset_, 1);
    sizeRow->addWidget(width_);
    sizeRow->addWidget(new QLabel(QStringLiteral("x"), this));
    sizeRow->addWidget(height_);
    form->addRow(tr("Size"), sizeRow);
    form->addRow(tr("Frame rate"), fps_);
    form->addRow(tr("Quality"), crf_);
    form->addRow(captions_);
    form->addRow(bar_);
    letters_->setObjectName("export-letters");
    scaleBar_->setObjectName("export-scale-bar");
    form->addRow(letters_);
    form->addRow(scaleBar_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(still_);
    buttons->addStretch(1);
    buttons->addWidget(export_);
    buttons->addWidget(cancel_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    layout->addLayout(buttons);
    cancel_->setEnabled(false);
    connect(browse, &QToolButton::clicked, this, &ExportDialog::browse);
    connect(export_, &QPushButton::clicked, this, &ExportDialog::startExport);
    connect(cancel_, &QPushButton::clicked, this, &ExportDialog::cancelExport);
    // The project's size and rate are the export's starting point (an opened project's too).
    // (The size preset stays: a 128 px tween still exports at 1080p, re-rendered.)
    connect(timeline_, &TimelineModel::settingsChanged, this, [this] {
        if (sizePreset_->currentData().toString().isEmpty()) setSize(timeline_->frameSize());
        fps_->setValue(timeline_->fps());
    });
    connect(sizePreset_, &QComboBox::currentIndexChanged, this, &ExportDialog::syncSizeBoxes);
    connect(still_, &QPushButton::clicked, this, &ExportDialog::browseStill);
    setSizePreset("1080p");
    syncSizeBoxes();
}

void ExportDialog::syncSizeBoxes() {
    const auto named = findFrameSize(sizePreset_->currentData().toString().toStdString());
    width_->setEnabled(!named);
    height_->setEnabled(!named);
    if (!named) return;
    width_->setValue(named->width);
    height_->setValue(named->height);
}

bool ExportDialog::setSizePreset(const QString& name) {
    const int i = sizePreset_->findData(name);
    if (i < 0 || name.isEmpty()) return false;
    sizePreset_->setCurrentIndex(i);
    return true;
}

void ExportDialog::setSize(int width, int height) {
    sizePreset_->setCurrentIndex(sizePreset_->findData(QString()));
    width_->setValue(width);
    height_->setValue(height);
}

QSize ExportDialog::frameSize() const { return {width_->value(), height_->value()}; }

video::ExportSettings ExportDialog::exportSettings() const {
    video::ExportSettings settings;
    settings.encoder.codec = video::parseCodec(codec_->currentText().toStdString(), "codec");
    settings.encoder.width = width_->value();
    settings.encoder.height = height_->value();
    settings.encoder.fps = fps_->value();
    settings.encoder.crf = crf_->value();
    settings.overlay.captions = captions_->isChecked();
    settings.overlay.progressBar = bar_->isChecked();
    // Drawn per frame from its camera and the volume's patient frame, as `export
    // --orientation-marker --scale-bar` does.
    settings.overlay.annotations.orientationMarker = letters_->isChecked();
    settings.overlay.annotations.scaleBar = scaleBar_->isChecked();
    return settings;
}

void ExportDialog::browseStill() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save still image"), dialogFolder(),
                                                      tr("PNG images (*.png)"));
    rememberFolder(path);
    if (path.isEmpty()) return;
    saveStill(path.endsWith(".png", Qt::CaseInsensitive) ? path : path + ".png");
}

void ExportDialog::showFailure(const QString& error) {
    lastError_ = error;
    status_->setText(error);
    emit failed(error);
}

bool ExportDialog::saveStill(const QString& path) {
    if (stillRunning_) return false;
    if (!studio_->volume() || !studio_->targetTf()) {
        lastError_ = tr("no view to save: open a volume first");
        emit failed(lastError_);
        return false;
    }
    lastError_.clear();
    stillRunning_ = true;
    still_->setEnabled(false);
    status_->setText(tr("rendering %1 x %2...").arg(width_->value()).arg(height_->value()));
    RenderSettings settings;
    settings.width = width_->value();
    settings.height = height_->value();
    QPointer<ExportDialog> self(this);
    (void)QtConcurrent::run(
        backgroundPool(), [self, volume = studio_->volume(), tf = *studio_->targetTf(),
                           camera = studio_->camera(), settings, path] {
            lowerThreadPriority();
            QString error;
            try {
                writePng(path.toStdString(), tfs::render(*volume, tf, camera, settings));
            } catch (const std::exception& e) {
                error = QString::fromStdString(e.what());
            }
            QMetaObject::invokeMethod(self, [self, error, path] {
                if (!self) return;
                self->stillRunning_ = false;
                self->still_->setEnabled(true);
                if (!error.isEmpty()) {
                    self->showFailure(error);
                } else {
                    self->status_->setText(tr("Wrote %1").arg(path));
                    emit self->stillSaved(path);
                }
            });
        });
    return true;
}

ExportDialog::~ExportDialog() {
    cancelExport();
    processEventsWhile([this] { return running(); });
}

void ExportDialog::setOutputPath(const QString& path) { path_->setText(path); }
void ExportDialog::setCodec(const QString& name) { codec_->setCurrentText(name); }
void ExportDialog::setSize(int pixels) { setSize(pixels, pixels); }

void ExportDialog::browse() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export video"), path_->text().isEmpty() ? dialogFolder() : path_->text());
    rememberFolder(path);
    if (!path.isEmpty()) path_->setText(path);
}

void ExportDialog::setRunning(bool running) {
    running_ = running;
    export_->setEnabled(!running);
    cancel_->setEnabled(running);
}

void ExportDialog::cancelExport() {
    if (cancelFlag_) cancelFlag_->store(true);
}

bool ExportDialog::startExport() {
    if (running_) return false;
    lastError_.clear();
    try {
        if (!studio_->volume()) throw InputError("no volume is open");
        if (timeline_->frames().empty())
            throw InputError("no frames yet: generate the tweens on the timeline first");
        if (path_->text().isEmpty()) throw InputError("choose the file to write");
        const timeline::Animation animation = timeline_->toAnimation(*studio_);
        timeline::Sequence sequence;
        sequence.frames = timeline_->frames();
        const std::vector<double> durations = timeline::frameDurations(animation, sequence);
        video::ExportSettings settings = exportSettings();
        auto flag = std::make_shared<std::atomic<bool>>(false);
        cancelFlag_ = flag;
        QPointer<ExportDialog> self(this);
        settings.pipeline.progress = [self, flag](const video::Progress& p) {
            QMetaObject::invokeMethod(self, [self, p] {
                if (!self) return;
                self->progress_->setRange(0, p.total);
                self->progress_->setValue(p.done);
                self->status_->setText(tr("%1 / %2 frames, %3 s left")
                                           .arg(p.done)
                                           .arg(p.total)
                                           .arg(p.etaSeconds, 0, 'f', 1));
            });
            return !flag->load();
        };
        const std::filesystem::path out = path_->text().toStdString();
        setRunning(true);
        status_->setText(tr("exporting..."));
        (void)QtConcurrent::run(backgroundPool(), [self, volume = studio_->volume(), animation,
                                                   sequence, durations, out, settings] {
            lowerThreadPriority();
            QString error;
            bool cancelled = false;
            try {
                (void)video::exportVideo(*volume, animation, sequence, durations, out, settings);
            } catch (const Cancelled&) {
                cancelled = true;
            } catch (const std::exception& e) {
                error = QString::fromStdString(e.what());
            }
            const QString path = QString::fromStdString(out.string());
            QMetaObject::invokeMethod(self, [self, error, cancelled, path] {
                if (!self) return;
                self->setRunning(false);
                if (cancelled) {
                    self->status_->setText(tr("Cancelled: nothing was written"));
                } else if (!error.isEmpty()) {
                    self->showFailure(error);
                } else {
                    self->status_->setText(tr("Wrote %1").arg(path));
                    emit self->exported(path);
                }
            });
        });
        return true;
    } catch (const std::exception& e) {
        showFailure(QString::fromStdString(e.what()));
        return false;
    }
}

}  // namespace tfs::gui
