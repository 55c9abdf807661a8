#include "timeline_panel.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <algorithm>
#include <cmath>
#include <optional>

#include "async_renderer.h"
#include "camera_moves.h"
#include "duration_ruler.h"
#include "method_names.h"
#include "segment_table.h"
#include "studio_model.h"
#include "tfs/core/error.h"
#include "tfs/timeline/lod.h"
#include "timeline_model.h"
#include "track_view.h"
#include "tween_runner.h"
#include "undo_commands.h"
#include "viewport_widget.h"
#include "vote_table.h"
#include "worker_priority.h"

namespace tfs::gui {
namespace {

/// Shows `value` unless the box already does: a box the user types in keeps its text.
void showValue(QDoubleSpinBox* box, double value) {
    const QSignalBlocker block(box);
    if (box->value() != value) box->setValue(value);
}

QString describeKeyframe(const timeline::Keyframe& key) {
    QString camera = QCoreApplication::translate("tfs::gui", "the project's camera");
    if (key.camera)
        camera =
            QCoreApplication::translate("tfs::gui", "own camera: azimuth %1, elevation %2, zoom %3")
                .arg(key.camera->azimuth)
                .arg(key.camera->elevation)
                .arg(key.camera->zoom);
    return QCoreApplication::translate("tfs::gui", "%1: %2, hold %3 s, %4")
        .arg(QString::fromStdString(key.label), QString::fromLatin1(timeline::toString(key.role)))
        .arg(key.hold)
        .arg(camera);
}

}  // namespace

TimelinePanel::TimelinePanel(StudioModel* studio, TimelineModel* timeline, QWidget* parent)
    : QWidget(parent),
      studio_(studio),
      timeline_(timeline),
      runner_(new TweenRunner(this)),
      thumbs_(new AsyncRenderer(this)),
      keys_(new QListWidget(this)),
      addKey_(new QPushButton(tr("Add target as keyframe"), this)),
      removeKey_(new QPushButton(tr("Remove keyframe"), this)),
      mergeKeys_(new QPushButton(tr("Merge selected (LOD)"), this)),
      table_(new SegmentTable(this)),
      generate_(new QPushButton(tr("Generate tweens"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      play_(new QPushButton(tr("Play"), this)),
      progress_(new QProgressBar(this)),
      scrub_(new QSlider(Qt::Horizontal, this)),
      frameLabel_(new QLabel(this)),
      preview_(new ViewportWidget(this)),
      ruler_(new DurationRuler(this)),
      tracks_(new TrackView(timeline, studio->undoStack(), this)),
      keyCamera_(new QPushButton(tr("Key camera"), this)),
      keyClipping_(new QPushButton(tr("Key clipping"), this)),
      keyCaption_(new QPushButton(tr("Caption..."), this)),
      cameraMove_(new QToolButton(this)),
      frameSize_(new QSpinBox(this)),
      fps_(new QDoubleSpinBox(this)),
      distortion_(new QDoubleSpinBox(this)),
      hold_(new QDoubleSpinBox(this)),
      timer_(new QTimer(this)),
      votes_(new VoteTable(this)) {
    configureWidgets();
    buildLayout();
    connectKeyframes();
    connectRuler();
    connectRunner();
    connectPlayback();
    connectTracks();
    showSettings();
}

void TimelinePanel::configureWidgets() {
    keys_->setViewMode(QListView::IconMode);
    keys_->setFlow(QListView::LeftToRight);
    keys_->setWrapping(false);
    keys_->setIconSize({96, 96});
    keys_->setFixedHeight(140);
    mergeKeys_->setToolTip(tr("Fuse successive keyframes (ctrl/shift-click to select) into one"));
    keys_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    cancel_->setEnabled(false);
    // The ranges are the project file's (timeline::validate): a box that clamped a file's value
    // would misreport it, one that went beyond would make a project that cannot be saved.
    frameSize_->setRange(1, 16384);
    frameSize_->setSuffix(tr(" px"));
    fps_->setRange(1, 240);
    fps_->setSuffix(tr(" fps"));
    distortion_->setRange(0, 1000);
    distortion_->setToolTip(tr("Fisheye distortion around the selected keyframe (0 = off)"));
    preview_->setPlaceholder(tr("Generate the tweens to preview the animation"));
    scrub_->setEnabled(false);
    hold_->setRange(0, 3600);
    hold_->setSingleStep(0.25);
    hold_->setSuffix(tr(" s"));
    votes_->setMaximumHeight(110);
    timer_->setSingleShot(true);
}

void TimelinePanel::buildLayout() {
    auto* keyButtons = new QHBoxLayout;
    keyButtons->addWidget(addKey_);
    keyButtons->addWidget(removeKey_);
    keyButtons->addWidget(mergeKeys_);
    keyButtons->addStretch(1);
    auto* form = new QFormLayout;
    form->addRow(tr("Frame size"), frameSize_);
    form->addRow(tr("Frame rate"), fps_);
    form->addRow(tr("Fisheye distortion"), distortion_);
    form->addRow(tr("Hold of the selected keyframe"), hold_);
    auto* runButtons = new QHBoxLayout;
    runButtons->addWidget(generate_);
    runButtons->addWidget(cancel_);
    auto* left = new QVBoxLayout;
    left->addWidget(new QLabel(tr("<b>LOD votes</b> (selected keyframes)"), this));
    left->addWidget(votes_);
    left->addWidget(new QLabel(tr("<b>Segments</b>"), this));
    left->addWidget(table_, 1);
    left->addLayout(form);
    left->addLayout(runButtons);
    left->addWidget(progress_);
    auto* playRow = new QHBoxLayout;
    playRow->addWidget(play_);
    playRow->addWidget(scrub_, 1);
    playRow->addWidget(frameLabel_);
    auto* right = new QVBoxLayout;
    right->addWidget(preview_, 1);
    right->addWidget(ruler_);
    right->addLayout(playRow);
    // The key buttons stand beside the track rows: a row of their own would make the tab too
    // tall for a 600-pixel screen.
    auto* trackButtons = new QVBoxLayout;
    trackButtons->addWidget(keyCamera_);
    trackButtons->addWidget(keyClipping_);
    trackButtons->addWidget(keyCaption_);
    trackButtons->addWidget(cameraMove_);
    trackButtons->addStretch(1);
    auto* trackRow = new QHBoxLayout;
    trackRow->addWidget(tracks_, 1);
    trackRow->addLayout(trackButtons);
    right->addLayout(trackRow);
    // The controls scroll rather than hold the window taller than a laptop screen.
    auto* controls = new QWidget(this);
    controls->setLayout(left);
    left->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(controls);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(controls->minimumSizeHint().width() +
                            scroll->verticalScrollBar()->sizeHint().width());
    auto* middle = new QHBoxLayout;
    middle->addWidget(scroll, 2);
    middle->addLayout(right, 3);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("<b>Keyframes</b>"), this));
    layout->addWidget(keys_);
    layout->addLayout(keyButtons);
    layout->addLayout(middle, 1);
}

void TimelinePanel::connectKeyframes() {
    connect(addKey_, &QPushButton::clicked, this, &TimelinePanel::addTargetAsKeyframe);
    connect(removeKey_, &QPushButton::clicked, this, &TimelinePanel::removeKeyframe);
    connect(mergeKeys_, &QPushButton::clicked, this, &TimelinePanel::mergeSelected);
    connect(frameSize_, &QSpinBox::valueChanged, timeline_, &TimelineModel::setFrameSize);
    connect(fps_, &QDoubleSpinBox::valueChanged, timeline_, &TimelineModel::setFps);
    connect(distortion_, &QDoubleSpinBox::valueChanged, this,
            [this](double d) { timeline_->setFisheye(std::max(0, keys_->currentRow()), d); });
    connect(hold_, &QDoubleSpinBox::valueChanged, this,
            [this](double s) { timeline_->setHold(keys_->currentRow(), s); });
    // The selected keyframe is the fisheye's focus.
    connect(keys_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row < 0) return;
        timeline_->setFisheye(row, timeline_->fisheyeDistortion());
        showSettings();
    });
    connect(keys_, &QListWidget::itemSelectionChanged, this, &TimelinePanel::updateVotes);
    connect(table_, &SegmentTable::segmentEdited, this,
            [this](int index, const timeline::Segment& after) {
                const auto& segments = timeline_->segments();
                if (index < 0 || index >= int(segments.size())) return;
                const timeline::Segment before = segments[index];
                if (before == after) return;
                studio_->undoStack()->push(new SetSegmentCommand(
                    timeline_, index, before, after,
                    tr("Segment %1: %2, %3 frames, %4")
                        .arg(QString::number(index + 1), methodName(after.method),
                             QString::number(after.frames),
                             QString::fromLatin1(timeline::toString(after.easing)))));
            });
    connect(timeline_, &TimelineModel::segmentsChanged, this,
            [this] { table_->setSegments(timeline_->segments()); });
    connect(timeline_, &TimelineModel::keyframesChanged, this, [this] {
        votes_->reset();
        rebuildKeyframes();
        updateVotes();
        table_->setSegments(timeline_->segments());
        showSettings();
        renderThumbnails();
    });
    connect(timeline_, &TimelineModel::settingsChanged, this, &TimelinePanel::showSettings);
    connect(timeline_, &TimelineModel::thumbnailChanged, this, [this](int i) {
        if (QListWidgetItem* item = keys_->item(i))
            item->setIcon(QIcon(QPixmap::fromImage(timeline_->thumbnails()[i])));
    });
    connect(studio_, &StudioModel::volumeChanged, this, &TimelinePanel::renderThumbnails);
    connect(thumbs_, &AsyncRenderer::rendered, this,
            [this](int i, const QImage& image) { timeline_->setThumbnail(i, image); });
}

void TimelinePanel::connectRuler() {
    connect(ruler_, &DurationRuler::frameClicked, scrub_, &QSlider::setValue);
    // Dragging a keyframe's edge on the ruler changes its hold live; the release is one undo step.
    // The frames may be older than the keyframes (one removed since): a stale key is ignored.
    auto known = [this](int key) { return key >= 0 && key < int(timeline_->keyframes().size()); };
    connect(ruler_, &DurationRuler::retimeStarted, this, [this, known](int key) {
        retimeKey_ = known(key) ? key : -1;
        if (retimeKey_ >= 0) holdAtPress_ = timeline_->keyframes()[key].hold;
    });
    connect(ruler_, &DurationRuler::retiming, this, [this](int key, double added) {
        if (key != retimeKey_) return;
        timeline_->setHold(key, holdAtPress_ + added);
        if (key == keys_->currentRow()) showValue(hold_, timeline_->keyframes()[key].hold);
    });
    connect(ruler_, &DurationRuler::retimeFinished, this, [this](int key) {
        if (key != retimeKey_) return;
        retimeKey_ = -1;
        const double after = timeline_->keyframes()[key].hold;
        if (after == holdAtPress_) return;
        studio_->undoStack()->push(new SetHoldCommand(timeline_, key, holdAtPress_, after,
                                                      tr("Retime keyframe %1").arg(key + 1)));
    });
}

void TimelinePanel::connectRunner() {
    connect(generate_, &QPushButton::clicked, this, &TimelinePanel::generate);
    connect(cancel_, &QPushButton::clicked, runner_, &TweenRunner::cancel);
    connect(runner_, &TweenRunner::segmentsDone, this, [this](int segments) {
        progress_->setRange(0, 1000);
        progress_->setValue(1000);
        progress_->setFormat(tr("%1 / %1 segments").arg(segments));
    });
    connect(runner_, &TweenRunner::workProgress, this, [this](const timeline::TweenProgress& p) {
        progress_->setRange(0, 1000);
        progress_->setValue(static_cast<int>(std::lround(1000 * p.fraction)));
        const QString left = p.eta < 0 ? tr("time left after the first in-between")
                                       : tr("about %1 s left").arg(p.eta, 0, 'f', 0);
        progress_->setFormat(p.solved == p.toSolve
                                 ? tr("%1 in-betweens solved").arg(p.toSolve)
                                 : tr("segment %1/%2, in-between %3/%4, generation "
                                      "%5/%6, %7")
                                       .arg(p.segment + 1)
                                       .arg(p.segments)
                                       .arg(p.inBetween)
                                       .arg(p.inBetweens)
                                       .arg(p.generation)
                                       .arg(p.maxGenerations)
                                       .arg(left));
    });
    auto idle = [this] {
        generate_->setEnabled(true);
        cancel_->setEnabled(false);
    };
    connect(runner_, &TweenRunner::finished, this,
            [this, idle](std::shared_ptr<const std::vector<timeline::Frame>> frames) {
                idle();
                timeline_->setFrames(*frames);
            });
    connect(runner_, &TweenRunner::cancelled, this, idle);
    connect(runner_, &TweenRunner::failed, this, [this, idle](const QString& message) {
        idle();
        emit studio_->error(message);
    });
}

void TimelinePanel::connectPlayback() {
    connect(timeline_, &TimelineModel::durationsChanged, this, [this] {
        showSettings();
        updateRuler();
    });
    connect(timeline_, &TimelineModel::framesChanged, this, [this] {
        const int n = int(timeline_->frames().size());
        scrub_->setEnabled(n > 0);
        scrub_->setRange(0, std::max(0, n - 1));
        scrub_->setValue(0);
        updateRuler();
        showFrame(0);
    });
    connect(scrub_, &QSlider::valueChanged, this, &TimelinePanel::showFrame);
    connect(play_, &QPushButton::clicked, this, [this] {
        if (timer_->isActive()) {
            timer_->stop();
            play_->setText(tr("Play"));
        } else if (!timeline_->frames().empty()) {
            play_->setText(tr("Stop"));
            timer_->start(0);
        }
    });
    // Each frame stays for its own display duration (holds, fisheye), then the next one shows.
    connect(timer_, &QTimer::timeout, this, [this] {
        const int n = int(timeline_->frames().size());
        if (n == 0) return;
        const int next = (scrub_->value() + 1) % n;
        scrub_->setValue(next);
        const auto durations = timeline_->displayDurations();
        if (next < int(durations.size())) timer_->start(int(1000 * durations[next]));
    });
}

void TimelinePanel::connectTracks() {
    keyCamera_->setToolTip(tr("Key the view's camera on the camera track at the playhead"));
    connect(keyCamera_, &QPushButton::clicked, this, &TimelinePanel::keyCamera);
    keyClipping_->setToolTip(
        tr("Key the studio's clipping (Edit tab, Clipping...) on the clipping track at the "
           "playhead"));
    connect(keyClipping_, &QPushButton::clicked, this, &TimelinePanel::keyClipping);
    keyCaption_->setToolTip(
        tr("Add a caption at the playhead, or edit the selected caption key (double-clicking a "
           "caption key edits it too); export with captions shows them"));
    connect(keyCaption_, &QPushButton::clicked, this, &TimelinePanel::openCaptionDialog);
    // Queued: the dialog's event loop runs after the double-click's handler has returned.
    connect(
        tracks_, &TrackView::captionActivated, this,
        [this](int index) {
            tracks_->select(TrackView::CaptionRow, index);
            openCaptionDialog();
        },
        Qt::QueuedConnection);
    cameraMove_->setText(tr("Camera move"));
    cameraMove_->setToolTip(
        tr("A turntable or an orbit to a standard view, from the playhead to "
           "the end, on the camera track"));
    cameraMove_->setPopupMode(QToolButton::InstantPopup);
    cameraMove_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    auto* moves = new QMenu(cameraMove_);
    connect(moves->addAction(tr("Turntable 360\u00b0")), &QAction::triggered, this,
            &TimelinePanel::addTurntable);
    moves->addSeparator();
    for (const NamedView v : {NamedView::Anterior, NamedView::Posterior, NamedView::Left,
                              NamedView::Right, NamedView::Superior, NamedView::Inferior})
        connect(moves->addAction(tr("Orbit to %1").arg(toString(v))), &QAction::triggered, this,
                [this, v] { addOrbitTo(v); });
    cameraMove_->setMenu(moves);
    connect(tracks_, &TrackView::error, studio_, &StudioModel::error);
    connect(tracks_, &TrackView::keyframeSelected, this, [this](int k) {
        if (k >= 0 && k < keys_->count()) keys_->setCurrentRow(k);
    });
    // The playhead picks the tweened frame nearest its time (the frame then sets the playhead).
    connect(tracks_, &TrackView::playheadMoved, this, [this](double t) {
        const auto& frames = timeline_->frames();
        if (frames.empty()) return;
        int best = 0;
        for (int i = 1; i < int(frames.size()); ++i)
            if (std::abs(frames[i].time - t) < std::abs(frames[best].time - t)) best = i;
        scrub_->setValue(best);
    });
}

void TimelinePanel::addTrackKey(AnyTrackKey key, const QString& text, double t) {
    timeline::Tracks after = timeline_->tracks();
    std::string why;
    const int got = insertKey(after, std::move(key), t, timeline_->end(), true, why);
    // One arg() for all: a caption's own %1 must not take the time.
    const QString at = QString::number(t, 'f', 2);
    if (got < 0) {
        emit studio_->error(tr("%1 at %2 s: %3").arg(text, at, QString::fromStdString(why)));
        return;
    }
    pushTracks(after, tr("%1 at %2 s").arg(text, at));
}

void TimelinePanel::pushTracks(const timeline::Tracks& after, const QString& text) {
    studio_->undoStack()->push(new SetTracksCommand(timeline_, timeline_->tracks(), after, text));
}

void TimelinePanel::keyCamera() {
    timeline::CameraKey key;
    key.camera = studio_->camera();
    addTrackKey(key, tr("Key camera"), tracks_->playhead());
}

void TimelinePanel::keyClipping() {
    timeline::ClippingKey key;
    key.clipping = studio_->clipping();
    addTrackKey(key, tr("Key clipping"), tracks_->playhead());
}

void TimelinePanel::addTurntable() {
    if (!studio_->volume()) return;
    timeline::Tracks after = timeline_->tracks();
    std::string why;
    const double t0 = tracks_->playhead(), t1 = timeline_->end();
    if (!gui::addTurntable(after, studio_->camera(), superiorAxis(studio_->volume()->volume()), t0,
                           t1, why))
        return emit studio_->error(tr("Turntable: %1").arg(QString::fromStdString(why)));
    pushTracks(after, tr("Turntable %1-%2 s").arg(t0, 0, 'f', 2).arg(t1, 0, 'f', 2));
}

void TimelinePanel::addOrbitTo(NamedView view) {
    if (!studio_->volume()) return;
    timeline::Tracks after = timeline_->tracks();
    std::string why;
    const double t0 = tracks_->playhead(), t1 = timeline_->end();
    if (!addOrbit(after, studio_->camera(), studio_->namedViewCamera(view), t0, t1, why))
        return emit studio_->error(tr("Orbit: %1").arg(QString::fromStdString(why)));
    pushTracks(after,
               tr("Orbit to %1 %2-%3 s").arg(toString(view)).arg(t0, 0, 'f', 2).arg(t1, 0, 'f', 2));
}

TimelinePanel::~TimelinePanel() {
    timer_->stop();
    while (merging_) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
}

bool TimelinePanel::mergeSelected() {
    std::vector<int> rows;
    for (const QModelIndex& index : keys_->selectionModel()->selectedRows())
        rows.push_back(index.row());
    std::sort(rows.begin(), rows.end());
    const bool run = rows.size() >= 2 && rows.back() - rows.front() + 1 == int(rows.size());
    if (merging_ || !run || !studio_->volume()) {
        if (!merging_) emit studio_->error(tr("Select two or more successive keyframes to merge"));
        return false;
    }
    timeline::Animation animation;
    try {
        animation = timeline_->toAnimation(*studio_);
    } catch (const std::exception& e) {
        emit studio_->error(QString::fromStdString(e.what()));
        return false;
    }
    std::vector<double> votes;
    for (int k : rows) votes.push_back(votes_->vote(k));
    const timeline::LodMerge merge{rows, votes};
    lastMerge_ = merge;
    OptimizerSettings optimizer;
    optimizer.maxGenerations = studio_->editSettings().generations;
    optimizer.population = studio_->editSettings().population;
    merging_ = true;
    QPointer<TimelinePanel> self(this);
    const quint64 revision = timeline_->revision();
    (void)QtConcurrent::run(backgroundPool(), [self, volume = studio_->volume(), animation, merge,
                                               optimizer, revision] {
        lowerThreadPriority();
        std::optional<timeline::Keyframe> merged;
        QString error;
        try {
            merged = timeline::fuseKeyframes(*volume, animation, merge, optimizer);
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(
            self, [self, animation, merge, merged, error, revision]() mutable {
                if (!self) return;
                self->merging_ = false;
                if (!merged) return emit self->studio_->error(error);
                // The merge replaces the whole timeline it started from: edits made meanwhile (or
                // another project opened) would be lost.
                if (self->timeline_->revision() != revision)
                    return emit self->studio_->error(
                        tr("The timeline changed during the merge: merge again"));
                QStringList labels;
                for (int k : merge.merge)
                    labels << QString::fromStdString(animation.keyframes[k].label);
                merged->label = labels.join('+').toStdString();
                timeline::replaceRun(animation, merge.merge.front(), merge.merge.back(), *merged);
                animation.lod.clear();  // the file's merges named the keyframes before this one
                self->timeline_->setFromAnimation(animation);
            });
    });
    return true;
}

void TimelinePanel::addTargetAsKeyframe() {
    if (!studio_->targetTf()) {
        emit studio_->error(tr("No target TF yet: open a volume and add a source first"));
        return;
    }
    const QString label = tr("key %1").arg(timeline_->keyframes().size() + 1);
    studio_->undoStack()->push(new AddKeyframeCommand(timeline_, *studio_->targetTf(), label,
                                                      tr("Add keyframe %1").arg(label)));
}

void TimelinePanel::removeKeyframe() {
    const int row = keys_->currentRow();
    if (row < 0 || row >= int(timeline_->keyframes().size())) return;
    studio_->undoStack()->push(new RemoveKeyframeCommand(
        timeline_, row,
        tr("Remove keyframe %1 (%2)")
            .arg(row + 1)
            .arg(QString::fromStdString(timeline_->keyframes()[row].label))));
}

void TimelinePanel::generate() {
    if (runner_->running()) return;
    try {
        if (!studio_->volume()) throw InputError("no volume is open");
        timeline::Animation animation = timeline_->toAnimation(*studio_);
        const timeline::SequenceOptions options = TimelineModel::tweenOptions(*studio_);
        progress_->setRange(0, 1000);
        progress_->setValue(0);
        progress_->setFormat(
            tr("linear and ot segments take no time; similarity ones report here"));
        if (runner_->start(studio_->volume(), std::move(animation), options)) {
            generate_->setEnabled(false);
            cancel_->setEnabled(true);
        }
    } catch (const std::exception& e) {
        emit studio_->error(QString::fromStdString(e.what()));
    }
}

void TimelinePanel::showFrame(int index) {
    const auto& images = timeline_->frameImages();
    if (index < 0 || index >= int(images.size())) {
        preview_->setImage({});
        frameLabel_->clear();
        return;
    }
    preview_->setImage(images[index]);
    ruler_->setCurrent(index);
    const timeline::Frame& f = timeline_->frames()[index];
    tracks_->setPlayhead(f.time);
    frameLabel_->setText(tr("frame %1 / %2 (segment %3, %4)")
                             .arg(index + 1)
                             .arg(images.size())
                             .arg(f.segment + 1)
                             .arg(f.keyframe ? tr("keyframe") : tr("tween")));
}

void TimelinePanel::updateRuler() {
    // Segment s step 0 shows keyframe s, its last step keyframe s + 1 (as displayDurations()).
    std::vector<int> keyOf;
    for (const timeline::Frame& f : timeline_->frames())
        keyOf.push_back(!f.keyframe ? -1 : f.step == 0 ? f.segment : f.segment + 1);
    ruler_->setFrames(timeline_->displayDurations(), std::move(keyOf));
}

void TimelinePanel::updateVotes() {
    std::vector<int> rows;
    for (const QModelIndex& index : keys_->selectionModel()->selectedRows())
        rows.push_back(index.row());
    std::sort(rows.begin(), rows.end());
    QStringList labels;
    for (int k : rows)
        if (k < int(timeline_->keyframes().size()))
            labels << QString::fromStdString(timeline_->keyframes()[k].label);
    votes_->setRows(rows, labels);
}

void TimelinePanel::rebuildKeyframes() {
    // Rebuilding is no choice of the user's: the selection (the fisheye's focus) stays as is.
    const QSignalBlocker block(keys_);
    const int current = keys_->currentRow();
    keys_->clear();
    for (std::size_t i = 0; i < timeline_->keyframes().size(); ++i) {
        QPixmap pixmap(96, 96);
        const QImage& thumb = timeline_->thumbnails()[i];
        if (thumb.isNull())
            pixmap.fill(QColor(40, 40, 46));
        else
            pixmap = QPixmap::fromImage(thumb);
        const timeline::Keyframe& key = timeline_->keyframes()[i];
        auto* item = new QListWidgetItem(QIcon(pixmap), QString::fromStdString(key.label));
        item->setToolTip(describeKeyframe(key));
        keys_->addItem(item);
    }
    keys_->setCurrentRow(std::min(current, keys_->count() - 1));
}

void TimelinePanel::showSettings() {
    {
        const QSignalBlocker block(frameSize_);
        if (frameSize_->value() != timeline_->frameSize())
            frameSize_->setValue(timeline_->frameSize());
    }
    showValue(fps_, timeline_->fps());
    showValue(distortion_, timeline_->fisheyeDistortion());
    const int focus = timeline_->fisheyeFocus();
    if (focus < keys_->count() && keys_->currentRow() != focus) {
        {
            const QSignalBlocker block(keys_);
            keys_->setCurrentRow(focus);
        }
        updateVotes();
    }
    const int row = keys_->currentRow();
    hold_->setEnabled(row >= 0);
    if (row >= 0) showValue(hold_, timeline_->keyframes()[row].hold);
    for (int i = 0; i < keys_->count() && i < int(timeline_->keyframes().size()); ++i)
        keys_->item(i)->setToolTip(describeKeyframe(timeline_->keyframes()[i]));
}

void TimelinePanel::renderThumbnails() {
    if (!studio_->volume()) return;
    for (int i = 0; i < int(timeline_->keyframes().size()); ++i) {
        const auto& key = timeline_->keyframes()[i];
        thumbs_->request(i,
                         {studio_->volume(), key.tf, key.camera.value_or(studio_->camera()), 96});
    }
}

}  // namespace tfs::gui
