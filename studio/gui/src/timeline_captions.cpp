// The caption track's keys written and edited in the studio (TimelinePanel's caption part): the
// dialog asks for the text and the display time, the panel checks them and pushes the change
// as one undo step.
#include <cmath>

#include "caption_dialog.h"
#include "studio_model.h"
#include "timeline_model.h"
#include "timeline_panel.h"
#include "track_view.h"

namespace tfs::gui {

namespace {

// Why a caption cannot be keyed as given; empty when it can.
QString captionProblem(const QString& text, double duration) {
    if (text.trimmed().isEmpty()) return QObject::tr("the text is blank");
    if (!(duration > 0.0) || !std::isfinite(duration))
        return QObject::tr("it must be shown for more than 0 s");
    return {};
}

}  // namespace

void TimelinePanel::addCaption(const QString& text, double duration, double t) {
    if (const QString why = captionProblem(text, duration); !why.isEmpty())
        return emit studio_->error(tr("Caption: %1").arg(why));
    timeline::CaptionKey key;
    key.text = text.trimmed().toStdString();
    key.duration = duration;
    addTrackKey(key, tr("Caption \"%1\"").arg(text.trimmed()), t);
}

void TimelinePanel::editCaption(int index, const QString& text, double duration) {
    timeline::Tracks after = timeline_->tracks();
    if (index < 0 || index >= int(after.captions.size())) return;
    if (const QString why = captionProblem(text, duration); !why.isEmpty())
        return emit studio_->error(tr("Caption: %1").arg(why));
    timeline::CaptionKey& key = after.captions[index];
    key.text = text.trimmed().toStdString();
    key.duration = duration;
    pushTracks(after, tr("Edit caption at %1 s").arg(QString::number(key.time, 'f', 2)));
}

void TimelinePanel::openCaptionDialog() {
    const bool editing = tracks_->selectedRow() == TrackView::CaptionRow &&
                         tracks_->selectedIndex() < int(timeline_->tracks().captions.size());
    const int index = editing ? tracks_->selectedIndex() : -1;
    timeline::CaptionKey key;
    if (editing) key = timeline_->tracks().captions[index];
    const double at = editing ? key.time : tracks_->playhead();
    CaptionDialog dialog(editing ? tr("Caption at %1 s").arg(at, 0, 'f', 2)
                                 : tr("New caption at %1 s").arg(at, 0, 'f', 2),
                         key, this);
    if (dialog.exec() != QDialog::Accepted) return;
    // At the time the dialog named: playback may have moved the playhead while it was open.
    if (editing)
        editCaption(index, dialog.text(), dialog.duration());
    else
        addCaption(dialog.text(), dialog.duration(), at);
}

}  // namespace tfs::gui
