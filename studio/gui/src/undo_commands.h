#pragma once
// Undoable changes of the document: the target TF (edits, TF editor, history), a source TF,
// a keyframe's hold (retiming on the timeline), the removal of a keyframe, the tracks and camera
// moves.
#include <QElapsedTimer>
#include <QUndoCommand>
#include <optional>

#include "tfs/core/camera.h"
#include "tfs/render/clipping.h"
#include "tfs/tf/transfer_function.h"
#include "timeline_model.h"

namespace tfs::gui {

class RenderController;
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

/// A change of the keyframes themselves. It applies only to the keyframes it left (undo) or
/// found (redo): another change of them since (a merge, a project opened) makes it obsolete.
/// It puts back the keyframe serial it had, so that the segment steps around it still
/// recognise their segments.
class KeyframeChangeCommand : public QUndoCommand {
  public:
    void undo() final;
    void redo() final;

  protected:
    KeyframeChangeCommand(TimelineModel* timeline, const QString& text)
        : QUndoCommand(text), timeline_(timeline) {}
    virtual void change() = 0;
    virtual void revert() = 0;
    TimelineModel* timeline_;

  private:
    quint64 before_ = 0, after_ = 0;  ///< serials around the change; after_ 0: not made yet
};

/// Removes a keyframe; undo puts it back with its segment, thumbnail and the tweens of before.
class RemoveKeyframeCommand : public KeyframeChangeCommand {
  public:
    RemoveKeyframeCommand(TimelineModel* timeline, int keyframe, const QString& text);

  private:
    void change() override;
    void revert() override;
    int keyframe_;
    RemovedKeyframe removed_;
};

/// Adds a keyframe at the end ("Add target as keyframe"); undo removes it with its segment, redo
/// puts it back as it was (thumbnail included).
class AddKeyframeCommand : public KeyframeChangeCommand {
  public:
    AddKeyframeCommand(TimelineModel* timeline, TransferFunction tf, QString label,
                       const QString& text);

  private:
    void change() override;
    void revert() override;
    TransferFunction tf_;
    QString label_;
    RemovedKeyframe removed_;  ///< index -1 until the first undo
};

/// A change of the camera, clipping or caption tracks (a key moved, added, pasted or deleted):
/// both states whole, the tracks are a few keys.
class SetTracksCommand : public QUndoCommand {
  public:
    SetTracksCommand(TimelineModel* timeline, timeline::Tracks before, timeline::Tracks after,
                     const QString& text);
    void undo() override;
    void redo() override;

  private:
    TimelineModel* timeline_;
    timeline::Tracks before_, after_;
};

/// A segment's method, frames or easing as set in the segment table. Successive frame counts of
/// one segment (each step of a spin box) merge into one undo step. Once the keyframes changed, the
/// segment is another's: undo and redo then change nothing and drop the step.
class SetSegmentCommand : public QUndoCommand {
  public:
    SetSegmentCommand(TimelineModel* timeline, int index, timeline::Segment before,
                      timeline::Segment after, const QString& text);
    void undo() override;
    void redo() override;
    [[nodiscard]] int id() const override { return 0x5e6; }
    bool mergeWith(const QUndoCommand* other) override;

  private:
    void apply(const timeline::Segment& segment);
    TimelineModel* timeline_;
    int index_;
    quint64 keyframes_;  ///< TimelineModel::keyframeSerial when made
    timeline::Segment before_, after_;
};

/// The segments' frame counts changed by moving a TF key on the track rows; their methods and
/// easings are left as they are then.
/// Once the keyframes changed (added, removed, merged) the counts belong to other segments:
/// undoing or redoing then changes nothing and drops the step, as SetClippingCommand does.
class SetSegmentFramesCommand : public QUndoCommand {
  public:
    SetSegmentFramesCommand(TimelineModel* timeline, std::vector<int> before,
                            std::vector<int> after, const QString& text);
    void undo() override;
    void redo() override;

  private:
    void apply(const std::vector<int>& frames);
    TimelineModel* timeline_;
    quint64 keyframes_;  ///< TimelineModel::keyframeSerial when made
    std::vector<int> before_, after_;
};

/// A change of the studio's clipping: a field of the clipping panel or a whole handle drag.
/// Its clippings are in the millimetres of the volume open when it was made: once another
/// volume is open, undoing or redoing it changes nothing and drops it from the stack (applying
/// them to the new volume would crop at meaningless places or fail to render).
class SetClippingCommand : public QUndoCommand {
  public:
    SetClippingCommand(StudioModel* model, Clipping before, Clipping after, const QString& text);
    void undo() override;
    void redo() override;

  private:
    /// Whether the volume this step was made for is still open; marks the step obsolete if not.
    bool sameVolume();

    StudioModel* model_;
    quint64 volume_;
    Clipping before_, after_;
};

/// A camera move: a whole drag, a view button, the best viewpoint. Wheel steps in quick
/// succession merge into one (a turn of the wheel is many events).
class SetCameraCommand : public QUndoCommand {
  public:
    SetCameraCommand(RenderController* renders, const Camera& before, const Camera& after,
                     const QString& text, bool zoomStep);
    void undo() override;
    void redo() override;
    int id() const override { return zoomStep_ ? kZoomId : -1; }
    bool mergeWith(const QUndoCommand* other) override;

  private:
    static constexpr int kZoomId = 0x7a6f6f6d;
    static constexpr int kMergeMs = 800;
    RenderController* renders_;
    Camera before_, after_;
    bool zoomStep_;
    QElapsedTimer sinceLast_;
};

}  // namespace tfs::gui
