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
#include "studio_model.h"
#include "tfs/core/error.h"
#include "tfs/export/pipeline.h"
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
      size_(new QSpinBox(this)),
      fps_(new QDoubleSpinBox(this)),
      crf_(new QSpinBox(this)),
      captions_(new QCheckBox(tr("Keyframe captions"), this)),
      bar_(new QCheckBox(tr("Progress bar"), this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)),
      export_(new QPushButton(tr("Export"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)) {
    setWindowTitle(tr("Export video"));
    setMinimumWidth(440);
    codec_->addItems({"h264", "h265", "vp9", "prores", "gif", "png"});
    size_->setRange(16, 4096);
    size_->setValue(timeline_->frameSize());
    size_->setSuffix(tr(" px"));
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
    form->addRow(tr("Size"), size_);
    form->addRow(tr("Frame rate"), fps_);
    form->addRow(tr("Quality"), crf_);
    form->addRow(captions_);
    form->addRow(bar_);
    auto* buttons = new QHBoxLayout;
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
    connect(timeline_, &TimelineModel::settingsChanged, this, [this] {
        size_->setValue(timeline_->frameSize());
        fps_->setValue(timeline_->fps());
    });
}

ExportDialog::~ExportDialog() {
    cancelExport();
    processEventsWhile([this] { return running_; });
}

void ExportDialog::setOutputPath(const QString& path) { path_->setText(path); }
void ExportDialog::setCodec(const QString& name) { codec_->setCurrentText(name); }
void ExportDialog::setSize(int pixels) { size_->setValue(pixels); }

void ExportDialog::browse() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export video"), path_->text());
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
        video::ExportSettings settings;
        settings.encoder.codec = video::parseCodec(codec_->currentText().toStdString(), "codec");
        settings.encoder.width = settings.encoder.height = size_->value();
        settings.encoder.fps = fps_->value();
        settings.encoder.crf = crf_->value();
        settings.overlay.captions = captions_->isChecked();
        settings.overlay.progressBar = bar_->isChecked();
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
        (void)QtConcurrent::run([self, volume = studio_->volume(), animation, sequence, durations,
                                 out, settings] {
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
                    self->lastError_ = error;
                    self->status_->setText(error);
                    emit self->failed(error);
                } else {
                    self->status_->setText(tr("Wrote %1").arg(path));
                    emit self->exported(path);
                }
            });
        });
        return true;
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        status_->setText(lastError_);
        emit failed(lastError_);
        return false;
    }
}

}  // namespace tfs::gui
