#include "undo_commands.h"

#include "render_controller.h"
#include "studio_model.h"

namespace tfs::gui {

SetTargetTfCommand::SetTargetTfCommand(StudioModel* model, std::optional<TransferFunction> before,
                                       TransferFunction after, const QString& text)
    : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)) {}

void SetTargetTfCommand::undo() {
    // Before the first edit there is no target: the first source stands in, as on opening.
    if (before_)
        model_->setTargetTf(*before_);
    else if (!model_->sources().empty())
        model_->setTargetTf(model_->sources().front().tf);
}

void SetTargetTfCommand::redo() { model_->setTargetTf(after_); }

SetSourceTfCommand::SetSourceTfCommand(StudioModel* model, int index, TransferFunction before,
                                       TransferFunction after, const QString& text)
    : QUndoCommand(text),
      model_(model),
      index_(index),
      before_(std::move(before)),
      after_(std::move(after)) {}

void SetSourceTfCommand::undo() { model_->setSourceTf(index_, before_); }
void SetSourceTfCommand::redo() { model_->setSourceTf(index_, after_); }

SetHoldCommand::SetHoldCommand(TimelineModel* timeline, int keyframe, double before, double after,
                               const QString& text)
    : QUndoCommand(text),
      timeline_(timeline),
      keyframe_(keyframe),
      before_(before),
      after_(after) {}

void SetHoldCommand::undo() { timeline_->setHold(keyframe_, before_); }
void SetHoldCommand::redo() { timeline_->setHold(keyframe_, after_); }

void KeyframeChangeCommand::undo() {
    if (timeline_->keyframeSerial() != after_) return setObsolete(true);
    revert();
    timeline_->setKeyframeSerial(before_);
}

void KeyframeChangeCommand::redo() {
    const bool first = after_ == 0;
    if (!first && timeline_->keyframeSerial() != before_) return setObsolete(true);
    if (first) before_ = timeline_->keyframeSerial();
    change();
    if (first) after_ = timeline_->keyframeSerial();
    timeline_->setKeyframeSerial(after_);
}

RemoveKeyframeCommand::RemoveKeyframeCommand(TimelineModel* timeline, int keyframe,
                                             const QString& text)
    : KeyframeChangeCommand(timeline, text), keyframe_(keyframe) {}

void RemoveKeyframeCommand::change() { removed_ = timeline_->removeKeyframe(keyframe_); }
void RemoveKeyframeCommand::revert() { timeline_->restoreKeyframe(removed_); }

AddKeyframeCommand::AddKeyframeCommand(TimelineModel* timeline, TransferFunction tf, QString label,
                                       const QString& text)
    : KeyframeChangeCommand(timeline, text), tf_(std::move(tf)), label_(std::move(label)) {}

void AddKeyframeCommand::change() {
    if (removed_.index < 0)
        timeline_->addKeyframe(tf_, label_);
    else
        timeline_->restoreKeyframe(removed_);
}

void AddKeyframeCommand::revert() {
    removed_ = timeline_->removeKeyframe(int(timeline_->keyframes().size()) - 1);
}

SetTracksCommand::SetTracksCommand(TimelineModel* timeline, timeline::Tracks before,
                                   timeline::Tracks after, const QString& text)
    : QUndoCommand(text),
      timeline_(timeline),
      before_(std::move(before)),
      after_(std::move(after)) {}

void SetTracksCommand::undo() { timeline_->setTracks(before_); }
void SetTracksCommand::redo() { timeline_->setTracks(after_); }

SetSegmentCommand::SetSegmentCommand(TimelineModel* timeline, int index, timeline::Segment before,
                                     timeline::Segment after, const QString& text)
    : QUndoCommand(text),
      timeline_(timeline),
      index_(index),
      keyframes_(timeline->keyframeSerial()),
      before_(before),
      after_(after) {}

void SetSegmentCommand::apply(const timeline::Segment& segment) {
    if (timeline_->keyframeSerial() != keyframes_) return setObsolete(true);
    timeline_->setSegment(index_, segment);
}

void SetSegmentCommand::undo() { apply(before_); }
void SetSegmentCommand::redo() { apply(after_); }

bool SetSegmentCommand::mergeWith(const QUndoCommand* other) {
    // Only runs of frame counts merge (a spin box's steps); a method or an easing is its own step.
    const auto framesOnly = [](const SetSegmentCommand& c) {
        return c.before_.method == c.after_.method && c.before_.easing == c.after_.easing;
    };
    const auto* next = dynamic_cast<const SetSegmentCommand*>(other);
    if (!next || next->index_ != index_ || next->keyframes_ != keyframes_ || !framesOnly(*this) ||
        !framesOnly(*next))
        return false;
    after_ = next->after_;
    setText(next->text());
    return true;
}

SetSegmentFramesCommand::SetSegmentFramesCommand(TimelineModel* timeline, std::vector<int> before,
                                                 std::vector<int> after, const QString& text)
    : QUndoCommand(text),
      timeline_(timeline),
      keyframes_(timeline->keyframeSerial()),
      before_(std::move(before)),
      after_(std::move(after)) {}

void SetSegmentFramesCommand::apply(const std::vector<int>& frames) {
    if (timeline_->keyframeSerial() != keyframes_) return setObsolete(true);
    timeline_->setSegmentFrames(frames);
}

void SetSegmentFramesCommand::undo() { apply(before_); }
void SetSegmentFramesCommand::redo() { apply(after_); }

SetClippingCommand::SetClippingCommand(StudioModel* model, Clipping before, Clipping after,
                                       const QString& text)
    : QUndoCommand(text),
      model_(model),
      volume_(model->volumeSerial()),
      before_(std::move(before)),
      after_(std::move(after)) {}

bool SetClippingCommand::sameVolume() {
    if (model_->volumeSerial() == volume_) return true;
    setObsolete(true);  // QUndoStack deletes an obsolete step after its undo() or redo()
    return false;
}

void SetClippingCommand::undo() {
    if (sameVolume()) model_->setClipping(before_);
}
void SetClippingCommand::redo() {
    if (sameVolume()) model_->setClipping(after_);
}

SetCameraCommand::SetCameraCommand(RenderController* renders, const Camera& before,
                                   const Camera& after, const QString& text, bool zoomStep)
    : QUndoCommand(text), renders_(renders), before_(before), after_(after), zoomStep_(zoomStep) {
    sinceLast_.start();
}

void SetCameraCommand::undo() { renders_->setCamera(before_, false); }
void SetCameraCommand::redo() { renders_->setCamera(after_, false); }

bool SetCameraCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = static_cast<const SetCameraCommand*>(other);
    if (sinceLast_.elapsed() > kMergeMs) return false;
    after_ = next->after_;
    sinceLast_.restart();
    return true;
}

}  // namespace tfs::gui
