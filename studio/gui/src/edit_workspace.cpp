#include "edit_workspace.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDataStream>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>
#include <map>

#include "clip_handles.h"
#include "clipping_panel.h"
#include "edit_runner.h"
#include "file_folders.h"
#include "history_labels.h"
#include "qt_image.h"
#include "render_controller.h"
#include "selection_canvas.h"
#include "source_slot_widget.h"
#include "studio_model.h"
#include "tfs/core/error.h"
#include "view_annotations.h"
#include "viewpoint_search.h"
#include "viewport_widget.h"

namespace tfs::gui {

EditWorkspace::EditWorkspace(StudioModel* model, RenderController* renders, QWidget* parent)
    : QWidget(parent),
      model_(model),
      renders_(renders),
      runner_(new EditRunner(this)),
      viewport_(new ViewportWidget(this)),
      run_(new QPushButton(tr("Run edit"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)),
      history_(new QListWidget(this)),
      size_(new QSpinBox(this)),
      generations_(new QSpinBox(this)),
      clipping_(new ClippingPanel(model, this)),
      handles_(new ClipHandles(viewport_, model)) {
    auto* slotsHost = new QWidget(this);
    slotsLayout_ = new QHBoxLayout(slotsHost);
    slotsLayout_->setContentsMargins(0, 0, 0, 0);
    sourcesScroll_ = new QScrollArea(this);
    sourcesScroll_->setObjectName(QStringLiteral("sources-scroll"));
    sourcesScroll_->setWidget(slotsHost);
    sourcesScroll_->setWidgetResizable(true);
    auto* addSource = new QPushButton(tr("Add source TF..."), this);
    auto* sourcesBox = new QWidget(this);
    auto* sourcesColumn = new QVBoxLayout(sourcesBox);
    sourcesColumn->setContentsMargins(0, 0, 0, 0);
    sourcesColumn->addWidget(new QLabel(tr("<b>Sources</b>: select features, set votes"), this));
    sourcesColumn->addWidget(sourcesScroll_, 1);
    sourcesColumn->addWidget(addSource, 0, Qt::AlignLeft);

    size_->setRange(32, 512);
    size_->setValue(model_->editSettings().size);
    size_->setSuffix(tr(" px"));
    // Each size re-renders every source: typing 256 must not render at 2 and 25 on the way.
    size_->setKeyboardTracking(false);
    generations_->setRange(1, 1000);
    generations_->setValue(model_->editSettings().generations);
    cancel_->setEnabled(false);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    auto* settings = new QFormLayout;
    settings->addRow(tr("Edit size"), size_);
    settings->addRow(tr("Generations"), generations_);
    auto* bestView = new QPushButton(tr("Best viewpoint"), this);
    bestView->setToolTip(
        tr("Turn the camera to the view that shows the selected features (or "
           "the whole target) best, by viewpoint entropy"));
    // The standard views from the patient frame, and back to the default camera.
    auto* views = new QHBoxLayout;
    views->addWidget(new QLabel(tr("View"), this));
    for (NamedView v : {NamedView::Anterior, NamedView::Posterior, NamedView::Left,
                        NamedView::Right, NamedView::Superior, NamedView::Inferior}) {
        const QString name = QString::fromLatin1(toString(v));
        auto* b = new QPushButton(name.left(1).toUpper(), this);
        b->setObjectName("view-" + name);
        b->setToolTip(tr("%1 view (from the patient frame, head up)").arg(name));
        b->setMaximumWidth(32);
        connect(b, &QPushButton::clicked, this, [this, v, name] {
            const Camera before = model_->camera();
            model_->showNamedView(v);
            renders_->moveCamera(before, model_->camera(), tr("%1 view").arg(name));
        });
        views->addWidget(b);
    }
    auto* reset = new QPushButton(tr("Reset"), this);
    reset->setObjectName("view-reset");
    reset->setToolTip(
        tr("The view the volume opened on: anterior for a volume with a patient frame"));
    connect(reset, &QPushButton::clicked, this, [this] {
        const Camera before = model_->camera();
        model_->resetView();
        renders_->moveCamera(before, model_->camera(), tr("Reset view"));
    });
    views->addWidget(reset);
    auto* orbit = new QComboBox(this);
    orbit->setObjectName("orbit-mode");
    orbit->addItems({tr("Turntable"), tr("Trackball")});
    orbit->setToolTip(
        tr("Turntable keeps the head upright (turns about the patient's superior axis); "
           "trackball turns freely and may roll the view"));
    orbit->setCurrentIndex(orbitMode() == OrbitMode::Trackball ? 1 : 0);
    connect(orbit, &QComboBox::currentIndexChanged, this,
            [](int i) { setOrbitMode(i == 1 ? OrbitMode::Trackball : OrbitMode::Turntable); });
    settings->insertRow(0, tr("Rotation"), orbit);
    // In the form, not the row of view buttons: that row sets the tab's least width (640 px).
    QCheckBox* letters = (new ViewAnnotations(viewport_, model_))->makeToggle(this);
    letters->setText(tr("Letters and scale bar"));
    auto* clip = new QPushButton(tr("Clipping..."), this);
    clip->setObjectName("clipping");
    clip->setToolTip(tr("Crop box and clip planes of every render and edit (mm)"));
    connect(clip, &QPushButton::clicked, this, [this] {
        clipping_->show();
        clipping_->raise();
    });
    auto* overlay = new QHBoxLayout;
    overlay->addWidget(letters);
    overlay->addWidget(handles_->makeToggle(this));
    overlay->addStretch(1);
    settings->insertRow(1, tr("Overlay"), overlay);

    views->addStretch(1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(bestView);
    // Here rather than in the overlay row: that row would set the tab's least width.
    buttons->addWidget(clip);
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    targetBox_ = new QWidget(this);
    auto* targetColumn = new QVBoxLayout(targetBox_);
    targetColumn_ = targetColumn;
    targetColumn->setContentsMargins(0, 0, 0, 0);
    // One line whatever the width (a wrapped title would shrink the viewport and re-render it);
    // the viewport's tooltip names the pan too.
    auto* targetTitle =
        new QLabel(tr("<b>Target</b>: left drag rotates, right drag or wheel zooms"), this);
    targetTitle->setToolTip(viewport_->toolTip());
    targetColumn->addWidget(targetTitle);
    targetColumn->addWidget(viewport_, 1);
    targetColumn->addLayout(views);
    targetColumn->addLayout(settings);
    targetColumn->addLayout(buttons);
    targetColumn->addWidget(progress_);
    // The status changes every generation: a label that asked for its text's width would
    // re-lay out (and repaint) the whole window each time.
    status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    // Nor may its text move the layout: the viewport would shrink and render again. Two lines,
    // wrapped: the target's column is only as wide as its square image, narrower than a search's
    // outcome on one line.
    status_->setWordWrap(true);
    status_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    status_->setFixedHeight(2 * status_->fontMetrics().lineSpacing());
    // That second line comes out of the viewport's least height, so that the window still
    // shrinks to 600 px high.
    viewport_->setMinimumHeight(std::max(96, 128 - status_->fontMetrics().lineSpacing()));
    targetColumn->addWidget(status_);

    split_ = new QSplitter(Qt::Horizontal, this);
    split_->addWidget(sourcesBox);
    split_->addWidget(targetBox_);
    split_->setStretchFactor(0, 3);
    split_->setStretchFactor(1, 2);
    split_->installEventFilter(this);
    // Once the user places the divider it stays where they put it.
    connect(split_, &QSplitter::splitterMoved, this, [this] { userSplit_ = true; });
    history_->setViewMode(QListView::IconMode);
    history_->setFlow(QListView::LeftToRight);
    history_->setWrapping(false);
    history_->setIconSize({64, 64});
    // Names say what changed and run long: two lines under each thumbnail, the rest elided
    // (the tooltip has it all).
    history_->setWordWrap(true);
    history_->setTextElideMode(Qt::ElideRight);
    history_->setGridSize({136, 98});
    history_->setFixedHeight(108);  // a row of thumbnails with two lines of text
    history_->setToolTip(
        tr("History: double-click to make a TF the target; right-click to "
           "add it as a source"));
    history_->setContextMenuPolicy(Qt::ActionsContextMenu);
    history_->setDragEnabled(true);
    history_->setDragDropMode(QAbstractItemView::DragOnly);
    setAcceptDrops(true);
    auto* asSource = new QAction(tr("Add as source"), history_);
    history_->addAction(asSource);
    connect(asSource, &QAction::triggered, this, [this] {
        const int i = history_->currentRow();
        if (i >= 0 && i < int(model_->history().size()))
            model_->addSource(model_->history()[i].tf, model_->history()[i].label);
    });
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(split_, 1);
    layout->addWidget(new QLabel(tr("<b>History</b> (double-click: use as target)"), this));
    layout->addWidget(history_);

    connect(addSource, &QPushButton::clicked, this, &EditWorkspace::addSourceDialog);
    connect(run_, &QPushButton::clicked, this, &EditWorkspace::runEdit);
    connect(bestView, &QPushButton::clicked, this, &EditWorkspace::bestViewpoint);
    connect(cancel_, &QPushButton::clicked, runner_, &EditRunner::cancel);
    connect(size_, &QSpinBox::valueChanged, model_, &StudioModel::setEditSize);
    connect(model_, &StudioModel::editSizeChanged, this, [this](int size) {
        const QSignalBlocker block(size_);
        size_->setValue(size);
    });
    connect(generations_, &QSpinBox::valueChanged, this,
            [this](int v) { model_->editSettings().generations = v; });
    connect(viewport_, &ViewportWidget::cameraEdited, renders_,
            [this](const Camera& c, bool interactive) { renders_->setCamera(c, interactive); });
    connectCameraMoves(viewport_, model_, renders_);
    connect(renders_, &RenderController::viewportRendered, viewport_, &ViewportWidget::setImage);
    connect(model_, &StudioModel::cameraChanged, this,
            [this] { viewport_->setCamera(model_->camera()); });
    connect(model_, &StudioModel::sourcesChanged, this, &EditWorkspace::rebuildSlots);
    connect(model_, &StudioModel::sourceChanged, this, [this](int i) {
        if (i < int(slots_.size())) slots_[i]->refresh();
    });
    connect(model_, &StudioModel::sourceDisplayChanged, this, [this](int i) {
        if (i < int(slots_.size())) slots_[i]->refresh();
    });
    // The source images are rendered again at their shown size once a resize settles.
    displaySettle_ = new QTimer(this);
    displaySettle_->setSingleShot(true);
    displaySettle_->setInterval(150);
    connect(displaySettle_, &QTimer::timeout, this, [this] {
        int side = 0;
        for (SourceSlotWidget* w : slots_)
            if (w->isVisible()) side = std::max(side, w->canvas()->shownSide());
        if (side > 0) renders_->setSourceDisplaySize(std::min(side, kMaxViewportRender), true);
    });
    connect(model_, &StudioModel::historyChanged, this, &EditWorkspace::rebuildHistory);
    // Another project: the last edit's outcome belonged to the one before.
    connect(model_, &StudioModel::cleared, this, [this] {
        progress_->setRange(0, 1);
        progress_->setValue(0);
        progress_->resetFormat();
        status_->clear();
        preview_ = QImage();
    });
    connect(history_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
        const int i = history_->row(item);
        if (i >= 0 && i < int(model_->history().size()))
            model_->changeTargetTf(model_->history()[i].tf,
                                   tr("Use %1").arg(model_->history()[i].label));
    });
    connect(runner_, &EditRunner::progress, this, [this](int gen, int max, double best, double) {
        progress_->setRange(0, max);
        progress_->setValue(std::min(gen, max));
        status_->setText(
            tr("generation %1 / %2, best energy %3").arg(gen).arg(max).arg(best, 0, 'f', 4));
    });
    // The best TF so far, rendered at the viewport's size in the background (not the search's
    // edit-size image scaled up); one that lands after the search ended is dropped.
    connect(runner_, &EditRunner::bestTf, this,
            [this](const TransferFunction& tf) { renders_->renderPreview(tf, runningCamera_); });
    connect(renders_, &RenderController::previewRendered, this, [this](const QImage& image) {
        if (!runner_->running()) return;
        preview_ = image;
        viewport_->setImage(image);
    });
    connect(runner_, &EditRunner::finished, this, &EditWorkspace::onFinished);
    connect(runner_, &EditRunner::cancelled, this, [this] {
        setRunning(false);
        status_->setText(tr("Cancelled: the target is unchanged"));
        viewport_->setImage(renders_->viewportImage());
    });
    connect(runner_, &EditRunner::failed, this, [this](const QString& message) {
        setRunning(false);
        status_->setText(tr("Edit failed"));
        viewport_->setImage(renders_->viewportImage());
        emit model_->error(message);
    });
    viewport_->setCamera(model_->camera());
}

namespace {

constexpr const char* kItemMime = "application/x-qabstractitemmodeldatalist";

}  // namespace

void EditWorkspace::dragEnterEvent(QDragEnterEvent* event) {
    if (event->source() == history_ && event->mimeData()->hasFormat(kItemMime))
        event->acceptProposedAction();
    else
        event->ignore();  // files go on to the main window
}

void EditWorkspace::dropEvent(QDropEvent* event) {
    if (event->source() != history_) return event->ignore();
    // Qt's item-model drag format: (row, column, role map) per dragged item.
    QByteArray encoded = event->mimeData()->data(kItemMime);
    QDataStream stream(&encoded, QIODevice::ReadOnly);
    while (!stream.atEnd()) {
        int row = 0, column = 0;
        QMap<int, QVariant> roles;
        stream >> row >> column >> roles;
        if (row >= 0 && row < int(model_->history().size()))
            model_->addSource(model_->history()[row].tf, model_->history()[row].label);
    }
    event->acceptProposedAction();
}

bool EditWorkspace::eventFilter(QObject* watched, QEvent* event) {
    if (watched == split_ && event->type() == QEvent::Resize) balanceColumns();
    return QWidget::eventFilter(watched, event);
}

void EditWorkspace::balanceColumns() {
    if (userSplit_ || split_->count() != 2) return;
    const int total = split_->width() - split_->handleWidth();
    // The target's image is square and as high as its column leaves it: a target column wider
    // than that adds only bars beside the image, while the source images beside it are squares
    // limited by their columns' widths. So the target takes its square (or its least width)
    // and the sources the rest.
    const int chrome = targetColumn_->sizeHint().height() - viewport_->sizeHint().height();
    const int square = split_->height() - chrome;
    const int sourcesLeast = sourcesScroll_->widget()->minimumSizeHint().width() +
                             2 * sourcesScroll_->frameWidth() +
                             sourcesScroll_->verticalScrollBar()->sizeHint().width();
    int target = std::max(square, targetBox_->minimumSizeHint().width());
    target =
        std::min(target, std::max(targetBox_->minimumSizeHint().width(), total - sourcesLeast));
    split_->setSizes({total - target, target});
}

SourceSlotWidget* EditWorkspace::slotWidget(int index) const {
    return index >= 0 && index < int(slots_.size()) ? slots_[index] : nullptr;
}

void EditWorkspace::addSourceDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Add source TF"), dialogFolder(),
                                                      tr("ParaView presets (*.json)"));
    rememberFolder(path);
    if (!path.isEmpty()) model_->addSourceFromFile(path);
}

void EditWorkspace::rebuildSlots() {
    for (SourceSlotWidget* w : slots_) {
        // Not deleted at once: the slot's own remove button may be what triggered this.
        slotsLayout_->removeWidget(w);
        w->hide();
        w->deleteLater();
    }
    slots_.clear();
    for (int i = 0; i < int(model_->sources().size()); ++i) {
        auto* w = new SourceSlotWidget(model_, i, this);
        w->setMinimumWidth(220);
        connect(w->canvas(), &SelectionCanvas::shownSizeChanged, displaySettle_,
                [this] { displaySettle_->start(); });
        slotsLayout_->addWidget(w);
        slots_.push_back(w);
    }
}

void EditWorkspace::rebuildHistory() {
    const auto& items = model_->history();
    while (history_->count() > int(items.size())) delete history_->takeItem(history_->count() - 1);
    for (int i = 0; i < int(items.size()); ++i) {
        if (i >= history_->count()) history_->addItem(new QListWidgetItem);
        QListWidgetItem* item = history_->item(i);
        item->setText(items[i].label);
        item->setToolTip(items[i].label + "\n" + describeTf(items[i].tf));
        QPixmap pixmap =
            items[i].thumbnail.isNull() ? QPixmap(72, 72) : QPixmap::fromImage(items[i].thumbnail);
        if (items[i].thumbnail.isNull()) pixmap.fill(QColor(40, 40, 46));
        item->setIcon(QIcon(pixmap));
    }
}

void EditWorkspace::moveCamera(const Camera& after, const QString& text) {
    renders_->moveCamera(model_->camera(), after, text);
}

void EditWorkspace::bestViewpoint() {
    if (!model_->volume() || !model_->targetTf()) return;
    std::vector<SelectedFeature> features;
    for (const SourceSlot& slot : model_->sources())
        if (slot.mask && slot.maskCamera) features.push_back({*slot.maskCamera, *slot.mask});
    status_->setText(tr("searching the best viewpoint..."));
    findBestViewAsync(
        this, model_->volume(), *model_->targetTf(), std::move(features), model_->camera().zoom,
        model_->clipping(),
        [this](const ViewScore& best) {
            // Patient-frame angles: the camera's own are VTK's about the renderer's Y axis.
            status_->setText(tr("best viewpoint: azimuth %1 (0 anterior, 90 left), elevation %2 "
                                "(90 from above), entropy %3")
                                 .arg(best.view.azimuth, 0, 'f', 0)
                                 .arg(best.view.elevation, 0, 'f', 0)
                                 .arg(best.score, 0, 'f', 3));
            moveCamera(best.camera, tr("Best viewpoint"));
        },
        [this](const QString& message) {
            status_->setText(tr("no best viewpoint (see the message)"));
            emit model_->error(message);
        });
}

void EditWorkspace::setRunning(bool running) {
    run_->setEnabled(!running);
    cancel_->setEnabled(running);
}

void EditWorkspace::runEdit() {
    if (runner_->running()) return;
    {
        const QSignalBlocker b1(size_), b2(generations_);
        size_->setValue(model_->editSettings().size);
        generations_->setValue(model_->editSettings().generations);
    }
    try {
        runningSlots_.clear();
        for (SourceSlotWidget* w : slots_) w->showResult({});
        EditRequest request = model_->buildRequest(&runningSlots_);
        runningOps_.clear();
        for (const EditOperation& op : request.operations) runningOps_.push_back(op.op);
        runningGenerations_ = request.optimizerSettings.maxGenerations;
        runningCamera_ = request.camera;
        preview_ = QImage();  // the last search's
        progress_->setRange(0, runningGenerations_);
        progress_->setValue(0);
        progress_->resetFormat();
        status_->setText(tr("searching..."));
        setRunning(runner_->start(model_->volume(), std::move(request)));
    } catch (const Error& e) {
        emit model_->error(QString::fromStdString(e.what()));
    }
}

void EditWorkspace::onFinished(std::shared_ptr<const EditResult> result) {
    setRunning(false);
    // The stall rule may end the search before the generations asked for: the bar ends at the
    // generations run and the line says why, instead of jumping to 100 %.
    const bool early = result->generations < runningGenerations_;
    QString reason = QString::fromStdString(result->stopReason);
    const QString convergedPrefix = QStringLiteral("converged: ");
    if (reason.startsWith(convergedPrefix)) reason = reason.mid(convergedPrefix.size());
    const QString how =
        early ? tr("converged after %1 of %2 generations (%3)")
                    .arg(result->generations)
                    .arg(runningGenerations_)
                    .arg(reason.isEmpty() ? tr("no reason given") : reason)
              : tr("%1 of %2 generations").arg(result->generations).arg(runningGenerations_);
    progress_->setRange(0, std::max(1, result->generations));
    progress_->setValue(progress_->maximum());
    if (early) progress_->setFormat(tr("converged at %v generations"));
    // No break between a number and its unit in the wrapped line.
    status_->setText(tr("%1; energy %2 (linear %3), %4\u00a0s")
                         .arg(how)
                         .arg(result->energy, 0, 'f', 4)
                         .arg(result->linear.energy, 0, 'f', 4)
                         .arg(result->seconds, 0, 'f', 1));
    status_->setToolTip(QString::fromStdString(result->stopReason));
    // Per source: S and, for fuse and blend, its share of what reaches the screen (energy.h).
    std::map<int, QStringList> lines;
    for (const TermReport& t : result->terms) {
        if (t.operation >= runningSlots_.size() || t.source >= runningSlots_[t.operation].size())
            continue;
        QString line = t.role == "remove" ? tr("removed: S %1").arg(t.similarity, 0, 'f', 2)
                       : t.role == "keep" ? tr("kept: S %1").arg(t.similarity, 0, 'f', 2)
                                          : tr("S %1").arg(t.similarity, 0, 'f', 2);
        if (t.visibilityShare >= 0)
            line += tr(", %1 % on screen").arg(100.0 * t.visibilityShare, 0, 'f', 0);
        if (t.role == "alpha" && t.presence >= 0)
            line += tr(", %1 % this image").arg(100.0 * t.presence, 0, 'f', 0);
        lines[runningSlots_[t.operation][t.source]] << line;
    }
    for (const auto& [slot, text] : lines)
        if (slot < int(slots_.size())) slots_[slot]->showResult(text.join(QStringLiteral("; ")));
    // Named by what it did (sources, votes, time), not just "Edit".
    model_->changeTargetTf(
        result->tf, describeEdit(model_->sources(), runningSlots_, runningOps_, result->seconds));
}

}  // namespace tfs::gui
