#include "modified_tracker.h"

#include <QUndoStack>

#include "timeline_model.h"

namespace tfs::gui {

ModifiedTracker::ModifiedTracker(QUndoStack* undo, TimelineModel* timeline, QObject* parent)
    : QObject(parent), undo_(undo), timeline_(timeline), savedRevision_(timeline->revision()) {
    connect(undo_, &QUndoStack::cleanChanged, this, &ModifiedTracker::update);
    connect(undo_, &QUndoStack::indexChanged, this, &ModifiedTracker::update);
    connect(timeline_, &TimelineModel::revisionChanged, this, &ModifiedTracker::update);
}

bool ModifiedTracker::modified() const {
    return unsaved_ || !undo_->isClean() || timeline_->revision() != savedRevision_;
}

void ModifiedTracker::markSaved() {
    undo_->setClean();
    savedRevision_ = timeline_->revision();
    unsaved_ = false;
    update();
}

void ModifiedTracker::markUnsaved() {
    unsaved_ = true;
    update();
}

void ModifiedTracker::update() {
    const bool now = modified();
    if (now == last_) return;
    last_ = now;
    emit modifiedChanged(now);
}

}  // namespace tfs::gui
