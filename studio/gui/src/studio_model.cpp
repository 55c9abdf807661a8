#include "studio_model.h"

#include <QFileInfo>
#include <QFutureWatcher>
#include <QtConcurrent>

#include "tfs/core/error.h"
#include "tfs/core/mask_ops.h"
#include "tfs/io/volume_io.h"
#include "tfs/tf/presets.h"
#include "tfs/tf/tf_io.h"
#include "undo_commands.h"
#include "worker_priority.h"

namespace tfs::gui {
namespace {

struct LoadOutcome {
    std::shared_ptr<const PreparedVolume> volume;
    QString error;
};

}  // namespace

StudioModel::StudioModel(QObject* parent) : QObject(parent) { camera_ = standardCamera(); }

StudioModel::~StudioModel() = default;

void StudioModel::openVolume(const QString& path, bool keepCamera) {
    if (loading_) {
        emit error(tr("%1: still loading the previous volume").arg(path));
        return;
    }
    loading_ = true;
    auto* watcher = new QFutureWatcher<LoadOutcome>(this);
    connect(watcher, &QFutureWatcher<LoadOutcome>::finished, this,
            [this, watcher, path, keepCamera] {
                const LoadOutcome outcome = watcher->result();
                watcher->deleteLater();
                loading_ = false;
                if (!outcome.volume) {
                    emit error(outcome.error);
                    return;
                }
                volume_ = outcome.volume;
                volumePath_ = path;
                ++volumeSerial_;
                clipping_ = {};
                const Volume& v = volume_->volume();
                // The view the last volume was turned to means nothing for this one: it opens on
                // its standard view, as in a fresh studio.
                if (!keepCamera) camera_ = standardCamera();
                emit volumeChanged();
                emit cameraChanged();
                // A volume opened with no TF shows its matching preset rather than a blank view.
                // (Kept out of the history and replaced by the first source added.)
                if (!target_) {
                    setTargetTf(makePreset(defaultPresetName(v), v));
                    presetTarget_ = true;
                }
                QString notices;
                for (const auto& n : v.notices) notices += "; " + QString::fromStdString(n);
                emit info(tr("Opened %1").arg(QFileInfo(path).fileName()) + notices);
            });
    watcher->setFuture(QtConcurrent::run(backgroundPool(), [path]() -> LoadOutcome {
        lowerThreadPriority();
        try {
            return {std::make_shared<const PreparedVolume>(loadVolume(path.toStdString())), {}};
        } catch (const std::exception& e) {
            return {nullptr, QString::fromStdString(e.what())};
        }
    }));
}

void StudioModel::setVolume(Volume volume, const QString& path) {
    volume_ = std::make_shared<const PreparedVolume>(std::move(volume));
    volumePath_ = path;
    ++volumeSerial_;
    clipping_ = {};
    emit volumeChanged();
}

void StudioModel::setClipping(const Clipping& clipping, bool interactive) {
    clipping_ = clipping;
    emit clippingChanged(interactive);
}

void StudioModel::setCamera(const Camera& camera) {
    camera_ = camera;
    emit cameraChanged();
}

void StudioModel::showNamedView(NamedView view) {
    if (!volume_) return;
    setCamera(namedViewCamera(view));
    const std::string n = viewFrameNotice(volume_->volume());
    if (!n.empty()) emit info(QString::fromStdString(n));
}

Camera StudioModel::namedViewCamera(NamedView view) const {
    if (!volume_) return camera_;
    Camera c = viewCamera(volume_->volume(), view, camera_);
    c.panX = c.panY = 0.0;  // a standard view is centred
    return c;
}

Camera StudioModel::standardCamera() const {
    Camera c;
    c.projection = camera_.projection;
    c.viewAngle = camera_.viewAngle;
    c.zoom = 1.3;
    if (volume_ && volume_->volume().orientationKnown)
        return viewCamera(volume_->volume(), NamedView::Anterior, c);
    // Without a patient frame there is no front to find: the sample CT head's face, whose
    // voxel axes run left, anterior, superior.
    c.azimuth = 180;
    c.elevation = 90;
    return c;
}

void StudioModel::resetView() { setCamera(standardCamera()); }

void StudioModel::setTargetTf(const TransferFunction& tf) {
    target_ = tf;
    emit targetChanged();
}

void StudioModel::changeTargetTf(const TransferFunction& tf, const QString& text) {
    presetTarget_ = false;
    undo_.push(new SetTargetTfCommand(this, target_, tf, text));
    addHistory(tf, text);
}

bool StudioModel::addSourceFromFile(const QString& path) {
    try {
        addSource(loadTransferFunction(path.toStdString()), QFileInfo(path).completeBaseName());
        return true;
    } catch (const std::exception& e) {
        emit error(QString::fromStdString(e.what()));
        return false;
    }
}

void StudioModel::addSource(const TransferFunction& tf, const QString& label) {
    if (!sources_.empty() && is2D(tf) != is2D(sources_.front().tf)) {
        emit error(tr("%1: the sources must all be 1D or all 2D TFs").arg(label));
        return;
    }
    SourceSlot slot;
    slot.label = label;
    slot.tf = tf;
    sources_.push_back(std::move(slot));
    if (!target_ || presetTarget_) setTargetTf(tf);
    presetTarget_ = false;
    addHistory(tf, label);
    emit sourcesChanged();
}

void StudioModel::removeSource(int index) {
    if (index < 0 || index >= int(sources_.size())) return;
    sources_.erase(sources_.begin() + index);
    emit sourcesChanged();
}

void StudioModel::setSourceImage(int index, std::shared_ptr<const Image> image) {
    if (index < 0 || index >= int(sources_.size())) return;
    // A render asked for before the edit size changed: the one at the new size follows.
    if (image && (image->width != settings_.size || image->height != settings_.size)) return;
    sources_[index].image = std::move(image);
    emit sourceChanged(index);
}

void StudioModel::setSourceDisplay(int index, const QImage& image) {
    if (index < 0 || index >= int(sources_.size())) return;
    sources_[index].display = image;
    emit sourceDisplayChanged(index);
}

void StudioModel::setSourceMask(int index, std::optional<Mask> mask) {
    if (index < 0 || index >= int(sources_.size())) return;
    sources_[index].drawnMask = mask;
    sources_[index].mask = std::move(mask);
    sources_[index].maskCamera = sources_[index].mask ? std::optional(camera_) : std::nullopt;
    emit sourceChanged(index);
}

void StudioModel::setSourceOp(int index, EditOp op) {
    if (index < 0 || index >= int(sources_.size())) return;
    sources_[index].op = op;
    emit sourceChanged(index);
}

void StudioModel::setSourceVote(int index, double vote) {
    if (index < 0 || index >= int(sources_.size())) return;
    sources_[index].vote = vote;
    emit sourceChanged(index);
}

void StudioModel::setSourceTf(int index, const TransferFunction& tf) {
    if (index < 0 || index >= int(sources_.size())) return;
    sources_[index].tf = tf;
    sources_[index].image.reset();
    sources_[index].display = QImage();
    emit sourceChanged(index);
}

void StudioModel::addHistory(const TransferFunction& tf, const QString& label,
                             const QImage& thumb) {
    history_.push_back({label, tf, thumb});
    emit historyChanged();
}

void StudioModel::setHistoryThumbnail(int index, const QImage& thumb) {
    if (index < 0 || index >= int(history_.size())) return;
    history_[index].thumbnail = thumb;
    emit historyChanged();
}

void StudioModel::setEditSize(int size) {
    if (size == settings_.size) return;
    settings_.size = size;
    for (int i = 0; i < int(sources_.size()); ++i) {
        SourceSlot& slot = sources_[i];
        slot.image.reset();
        if (slot.drawnMask) slot.mask = resizeMask(*slot.drawnMask, size, size);
        emit sourceChanged(i);
    }
    emit editSizeChanged(size);
}

void StudioModel::clearDocument() {
    undo_.clear();
    sources_.clear();
    history_.clear();
    target_.reset();
    presetTarget_ = false;
    emit sourcesChanged();
    emit historyChanged();
    emit targetChanged();
    emit cleared();
}

void StudioModel::clearThumbnails() {
    for (HistoryItem& item : history_) item.thumbnail = QImage();
    emit historyChanged();
}

EditRequest StudioModel::buildRequest(std::vector<std::vector<int>>* slotIndices) const {
    if (!volume_) throw InputError("no volume is open");
    EditRequest request;
    request.camera = camera_;
    request.render.width = request.render.height = settings_.size;
    request.render.clipping = clipping_;
    request.metric = settings_.metric;
    request.optimizerSettings.maxGenerations = settings_.generations;
    request.optimizerSettings.population = settings_.population;
    request.optimizerSettings.seed = settings_.seed;
    request.optimizerSettings.stallGenerations = settings_.stallGenerations;
    // One operation per kind, in the order fuse, blend, delete, as the edit spec groups them.
    for (EditOp op : {EditOp::Fuse, EditOp::Blend, EditOp::Delete}) {
        EditOperation operation;
        operation.op = op;
        std::vector<int> used;
        for (int i = 0; i < int(sources_.size()); ++i) {
            const SourceSlot& slot = sources_[i];
            if (slot.op != op || (op != EditOp::Blend && !slot.mask)) continue;
            used.push_back(i);
            EditSource source;
            source.label = slot.label.toStdString();
            source.tf = slot.tf;
            source.weight = slot.vote;
            source.mask = slot.mask;
            source.camera = slot.maskCamera;
            operation.sources.push_back(std::move(source));
        }
        if (operation.sources.empty()) continue;
        request.operations.push_back(std::move(operation));
        if (slotIndices) slotIndices->push_back(std::move(used));
    }
    if (request.operations.empty())
        throw InputError("select a region on at least one source (rectangle tool) first");
    return request;
}

}  // namespace tfs::gui
