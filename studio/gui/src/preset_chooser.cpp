#include "preset_chooser.h"

#include <QAbstractItemView>
#include <QPointer>
#include <QtConcurrent>

#include "qt_image.h"
#include "studio_model.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/presets.h"
#include "undo_commands.h"
#include "worker_priority.h"

namespace tfs::gui {

namespace {
constexpr int kThumbnail = 48;  // px: a glance at what the preset shows, not a preview
}

PresetChooser::PresetChooser(StudioModel* model, QWidget* parent)
    : QComboBox(parent), model_(model) {
    setObjectName("preset-chooser");
    // Full-size thumbnails in the opened list; the closed box stays one line high.
    setIconSize({20, 20});
    view()->setIconSize({kThumbnail, kThumbnail});
    // The descriptions are long; the list shows them whole, the closed box needs no width.
    setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    setMinimumContentsLength(12);
    setToolTip(
        tr("Built-in presets: CT ones in Hounsfield units, MR ones on the volume's "
           "percentiles; the thumbnails show each on this volume from this view"));
    addItem(tr("Presets..."), QString());
    for (const PresetInfo& p : presetList())
        addItem(QString::fromStdString(p.name + " - " + p.description),
                QString::fromStdString(p.name));
    connect(this, &QComboBox::activated, this, [this](int index) {
        const QString name = itemData(index).toString();
        setCurrentIndex(0);
        if (!name.isEmpty()) choose(name);
    });
    connect(model_, &StudioModel::volumeChanged, this, &PresetChooser::renderThumbnails);
    renderThumbnails();
}

bool PresetChooser::choose(const QString& name) {
    const auto volume = model_->volume();
    if (!volume || findData(name) < 0) return false;
    const TransferFunction tf = makePreset(name.toStdString(), volume->volume());
    const QString what = tr("preset %1").arg(name);
    model_->undoStack()->push(new SetTargetTfCommand(model_, model_->targetTf(), tf, what));
    model_->addHistory(tf, what);
    return true;
}

void PresetChooser::showPopup() {
    // Thumbnails follow the view when the list is opened, not during every drag.
    if (!(model_->camera() == rendered_)) renderThumbnails();
    QComboBox::showPopup();
}

void PresetChooser::renderThumbnails() {
    const auto volume = model_->volume();
    ready_ = false;
    if (!volume) return;
    rendered_ = model_->camera();
    const quint64 request = ++request_;
    QPointer<PresetChooser> self(this);
    (void)QtConcurrent::run(backgroundPool(), [self, volume, camera = model_->camera(), request] {
        lowerThreadPriority();
        RenderSettings settings;
        settings.width = settings.height = kThumbnail;
        std::vector<QImage> images;
        for (const PresetInfo& p : presetList())
            images.push_back(toQImage(
                tfs::render(*volume, makePreset(p.name, volume->volume()), camera, settings)));
        QMetaObject::invokeMethod(self, [self, images = std::move(images), request] {
            if (!self || request != self->request_) return;  // a newer volume or view
            for (std::size_t i = 0; i < images.size(); ++i)
                self->setItemIcon(int(i) + 1, QIcon(QPixmap::fromImage(images[i])));
            self->ready_ = true;
            emit self->thumbnailsRendered();
        });
    });
}

}  // namespace tfs::gui
