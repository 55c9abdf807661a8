#pragma once
// Whether the document differs from its project file: the undo stack away from its clean state,
// or a timeline change the undo stack does not hold (keyframes, segments, holds, size, rate,
// fisheye). The window asks before such changes are lost.
#include <QObject>

class QUndoStack;

namespace tfs::gui {

class TimelineModel;

class ModifiedTracker : public QObject {
    Q_OBJECT
  public:
    ModifiedTracker(QUndoStack* undo, TimelineModel* timeline, QObject* parent = nullptr);

    [[nodiscard]] bool modified() const;
    /// The document now matches its file (saved or just opened).
    void markSaved();
    /// The document matches no file (e.g. a recovered session).
    void markUnsaved();

  signals:
    void modifiedChanged(bool modified);

  private:
    void update();

    QUndoStack* undo_;
    TimelineModel* timeline_;
    quint64 savedRevision_;
    bool unsaved_ = false;
    bool last_ = false;
};

}  // namespace tfs::gui
