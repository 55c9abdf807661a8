#pragma once
// Undoable changes of the document: the target TF (edits, TF editor, history), a source TF,
// a keyframe's hold (retiming on the timeline) and the removal of a keyframe.
#include <QUndoCommand>
#include <optional>

#include "tfs/tf/transfer_function.h"
#include "timeline_model.h"

namespace tfs::gui {

class StudioModel;

class SetTargetTfCommand : public QUndoCommand {
  public:
    SetTargetTfCommand(StudioModel* model, std::optional<TransferFunction> before,
                       TransferFunction after, const QString& text);
    void undo() override;
    void redo() override;

  private:
    StudioModel* model_;
    std::optional<TransferFunction> before_;
    TransferFunction after_;
};

class SetSourceTfCommand : public QUndoCommand {
  public:
    SetSourceTfCommand(StudioModel* model, int index, TransferFunction before,
                       TransferFunction after, const QString& text);
    void undo() override;
    void redo() override;

  private:
    StudioModel* model_;
    int index_;
    TransferFunction before_, after_;
};

class SetHoldCommand : public QUndoCommand {
  public:
    SetHoldCommand(TimelineModel* timeline, int keyframe, double before, double after,
                   const QString& text);
    void undo() override;
    void redo() override;

  private:
    TimelineModel* timeline_;
    int keyframe_;
    double before_, after_;
};

/// Removes a keyframe; undo puts it back with its segment, thumbnail and the tweens of before.
class RemoveKeyframeCommand : public QUndoCommand {
  public:
    RemoveKeyframeCommand(TimelineModel* timeline, int keyframe, const QString& text);
    void undo() override;
    void redo() override;

  private:
    TimelineModel* timeline_;
    int keyframe_;
    RemovedKeyframe removed_;
};

}  // namespace tfs::gui
