#include "render_controller.h"

#include "studio_model.h"
#include "undo_commands.h"

namespace tfs::gui {

RenderController::RenderController(StudioModel* model, QObject* parent)
    : QObject(parent), model_(model) {
    connect(&renderer_, &AsyncRenderer::rendered, this, &RenderController::onRendered);
    connect(&renderer_, &AsyncRenderer::failed, model_,
            [this](int, const QString& message) { emit model_->error(message); });
    connect(model_, &StudioModel::volumeChanged, this, [this] {
        renderViewport(fullSize_);
        renderAllSources();
        thumbnailsAsked_.clear();
        model_->clearThumbnails();
    });
    connect(model_, &StudioModel::targetChanged, this, [this] { renderViewport(fullSize_); });
    connect(model_, &StudioModel::sourcesChanged, this, &RenderController::renderAllSources);
    // The sources are what an edit compares against: they show the clipped volume too, once
    // a handle drag ends.
    connect(model_, &StudioModel::clippingChanged, this, [this](bool interactive) {
        renderViewport(interactive ? interactiveSize_ : fullSize_);
        if (!interactive) renderAllSources();
    });
    connect(model_, &StudioModel::sourceChanged, this, [this](int i) {
        // A new edit size leaves the display copy as it was; a new TF drops it too.
        if (i < int(model_->sources().size()) && !model_->sources()[i].image)
            renderSource(i, model_->sources()[i].display.isNull());
    });
    connect(model_, &StudioModel::historyChanged, this, &RenderController::renderMissingThumbnails);
}

void RenderController::setViewportSizes(int full, int interactive, bool rerender) {
    const bool changed = full != fullSize_;
    fullSize_ = full;
    interactiveSize_ = interactive;
    if (rerender && changed) renderViewport(fullSize_);
}

void RenderController::setSourceDisplaySize(int side, bool rerender) {
    if (side == displaySize_) return;
    displaySize_ = side;
    if (rerender)
        for (int i = 0; i < int(model_->sources().size()); ++i) renderSourceDisplay(i);
}

void RenderController::renderPreview(const TransferFunction& tf, const Camera& camera) {
    // Clipped as the search scores it.
    if (model_->volume())
        renderer_.request(Preview, {model_->volume(), tf, camera, fullSize_, model_->clipping()});
}

void RenderController::setCamera(const Camera& camera, bool interactive) {
    model_->setCamera(camera);
    renderViewport(interactive ? interactiveSize_ : fullSize_);
    // Sources follow the camera once the drag ends (their masks belong to the old view).
    if (!interactive) renderAllSources();
}

void RenderController::moveCamera(const Camera& before, const Camera& after, const QString& text,
                                  bool zoomStep) {
    if (before ==
        after) {  // a click without a drag: still back to full resolution, but no undo step
        setCamera(after, false);
        return;
    }
    model_->undoStack()->push(new SetCameraCommand(this, before, after, text, zoomStep));
}

void RenderController::renderViewport(int size) {
    if (!model_->volume() || !model_->targetTf()) return;
    lastViewportSize_ = size;
    renderer_.request(Viewport, {model_->volume(), *model_->targetTf(), model_->camera(), size,
                                 model_->clipping()});
}

void RenderController::renderSource(int index, bool display) {
    if (!model_->volume()) return;
    const SourceSlot& slot = model_->sources()[index];
    renderer_.request(SourceBase + index, {model_->volume(), slot.tf, model_->camera(),
                                           model_->editSettings().size, model_->clipping()});
    if (display || displaySize_ <= model_->editSettings().size) renderSourceDisplay(index);
}

void RenderController::renderSourceDisplay(int index) {
    if (!model_->volume()) return;
    // Shown no larger than the edit size, the edit-size image is as sharp as a copy would be.
    if (displaySize_ <= model_->editSettings().size) {
        if (!model_->sources()[index].display.isNull()) model_->setSourceDisplay(index, {});
        return;
    }
    const SourceSlot& slot = model_->sources()[index];
    renderer_.request(SourceDisplayBase + index, {model_->volume(), slot.tf, model_->camera(),
                                                  displaySize_, model_->clipping()});
}

void RenderController::renderAllSources() {
    for (int i = 0; i < int(model_->sources().size()); ++i) renderSource(i);
}

void RenderController::renderMissingThumbnails() {
    if (!model_->volume()) return;
    const auto& history = model_->history();
    for (int i = 0; i < int(history.size()); ++i)
        if (history[i].thumbnail.isNull() && !thumbnailsAsked_.contains(i)) {
            thumbnailsAsked_.insert(i);
            renderer_.request(HistoryBase + i,
                              {model_->volume(), history[i].tf, model_->camera(), thumbnailSize_});
        }
}

void RenderController::onRendered(int channel, const QImage& image,
                                  std::shared_ptr<const Image> raw) {
    if (channel == Viewport) {
        viewport_ = image;
        emit viewportRendered(image);
    } else if (channel == Preview) {
        emit previewRendered(image);
    } else if (channel >= HistoryBase) {
        thumbnailsAsked_.remove(channel - HistoryBase);
        model_->setHistoryThumbnail(channel - HistoryBase, image);
    } else if (channel >= SourceDisplayBase) {
        // One asked for before the shown size changed: the one at the new size follows.
        if (image.width() == displaySize_)
            model_->setSourceDisplay(channel - SourceDisplayBase, image);
    } else if (channel >= SourceBase) {
        model_->setSourceImage(channel - SourceBase, std::move(raw));
    }
}

}  // namespace tfs::gui
