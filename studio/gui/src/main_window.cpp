#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "comparison_panel.h"
#include "edit_runner.h"
#include "edit_workspace.h"
#include "file_folders.h"
#ifdef TFS_STUDIO_HAVE_EXPORT
#include "export_dialog.h"
#endif
#include "async_renderer.h"
#include "message_bar.h"
#include "modified_tracker.h"
#include "render_controller.h"
#include "studio_model.h"
#include "tf_panel.h"
#include "tfs/core/error.h"
#include "tfs/core/views.h"
#include "tfs/render/clipping.h"
#include "tfs/timeline/project.h"
#include "timeline_model.h"
#include "timeline_panel.h"
#include "tween_runner.h"

namespace tfs::gui {
namespace {

constexpr int kMaxRecent = 8;
constexpr int kAutosaveMs = 2 * 60 * 1000;

/// A JSON file holding an array is a TF preset; one holding an object is a project.
bool looksLikePreset(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return false;
    for (char c : f.read(4096))
        if (!QChar(c).isSpace()) return c == '[';
    return false;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      model_(new StudioModel(this)),
      timeline_(new TimelineModel(this)),
      renders_(new RenderController(model_, this)),
      messages_(new MessageBar(this)),
      tabs_(new QTabWidget(this)),
      edit_(new EditWorkspace(model_, renders_, this)),
      tfPanel_(new TfPanel(model_, renders_, this)),
      timelinePanel_(new TimelinePanel(model_, timeline_, this)),
      comparison_(new ComparisonPanel(model_, timeline_, this)),
      autosaveTimer_(new QTimer(this)),
      modified_(new ModifiedTracker(model_->undoStack(), timeline_, this)) {
    updateTitle();
    setAcceptDrops(true);
    tabs_->addTab(edit_, tr("&Edit"));
    tabs_->addTab(tfPanel_, tr("&Transfer function"));
    tabs_->addTab(timelinePanel_, tr("Time&line"));
    tabs_->addTab(comparison_, tr("&Compare"));
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(messages_);
    layout->addWidget(tabs_, 1);
    setCentralWidget(central);
    buildMenus();

    connect(model_, &StudioModel::error, messages_, &MessageBar::showError);
    connect(model_, &StudioModel::info, this,
            [this](const QString& text) { statusBar()->showMessage(text, 5000); });
    connect(model_, &StudioModel::volumeChanged, this, [this] {
        updateTitle();
        if (messages_->kind() == MessageBar::Kind::Error) messages_->hide();
    });
    connect(modified_, &ModifiedTracker::modifiedChanged, this, &MainWindow::updateTitle);
    connect(autosaveTimer_, &QTimer::timeout, this, &MainWindow::autosave);
    autosaveTimer_->start(kAutosaveMs);
    resize(1200, 800);
    offerRecovery();
}

ExportDialog* MainWindow::exportDialog() {
#ifdef TFS_STUDIO_HAVE_EXPORT
    if (!exportDialog_) {
        exportDialog_ = new ExportDialog(model_, timeline_, this);
        connect(exportDialog_, &ExportDialog::failed, messages_, &MessageBar::showError);
        connect(exportDialog_, &ExportDialog::exported, this, [this](const QString& path) {
            statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
        });
    }
#endif
    return exportDialog_;
}

MainWindow::~MainWindow() {
#ifdef TFS_STUDIO_HAVE_EXPORT
    delete exportDialog_;  // waits for a running export
#endif
    // Workers post their results back to the model and the widgets: let every one of them end
    // before anything they point at goes, then take the widgets down before the model.
    edit_->runner()->cancel();
    timelinePanel_->runner()->cancel();
    edit_->runner()->wait();
    timelinePanel_->runner()->wait();
    renders_->renderer()->waitForIdle();
    timelinePanel_->thumbnailRenderer()->waitForIdle();
    delete tabs_;
    delete renders_;
    delete timeline_;
    delete model_;
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open Volume..."), QKeySequence::Open, this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open volume"), dialogFolder(),
            tr("Volumes (*.nhdr *.nrrd *.mhd *.mha *.nii *.nii.gz *.vti);;All files (*)"));
        rememberFolder(path);
        if (!path.isEmpty()) openVolume(path);
    });
    file->addAction(tr("Open &Project..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this,
                    [this] {
                        const QString path = QFileDialog::getOpenFileName(
                            this, tr("Open project"), dialogFolder(), tr("Projects (*.json)"));
                        rememberFolder(path);
                        if (!path.isEmpty()) openProject(path);
                    });
    file->addAction(tr("&Save Project..."), QKeySequence::Save, this,
                    &MainWindow::saveCurrentProject);
    [[maybe_unused]] QAction* exportAction =
        file->addAction(tr("&Export Video..."), QKeySequence(Qt::CTRL | Qt::Key_E), this, [this] {
            if (ExportDialog* d = exportDialog()) d->show();
        });
#ifndef TFS_STUDIO_HAVE_EXPORT
    exportAction->setEnabled(false);
#endif
    file->addAction(tr("Add Source &TF..."), QKeySequence(Qt::CTRL | Qt::Key_T), edit_,
                    &EditWorkspace::addSourceDialog);
    recentMenu_ = file->addMenu(tr("&Recent Files"));
    rebuildRecentMenu();
    file->addAction(tr("Recover Last &Session"), this, [this] { openProject(recoveryPath()); });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = model_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = model_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("&Run Edit"), QKeySequence(Qt::CTRL | Qt::Key_Return), edit_,
                    &EditWorkspace::runEdit);
    edit->addAction(tr("Add Target as &Keyframe"), QKeySequence(Qt::CTRL | Qt::Key_K),
                    timelinePanel_, &TimelinePanel::addTargetAsKeyframe);
    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* expert = view->addAction(tr("&Expert Mode (show and edit TFs)"));
    expert->setCheckable(true);
    expert->setChecked(true);
    expert->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    // Non-experts work on images only: the TF editor tab goes away, the images stay.
    connect(expert, &QAction::toggled, this,
            [this](bool on) { tabs_->setTabVisible(tabs_->indexOf(tfPanel_), on); });
    edit->addAction(tr("&Generate Tweens"), QKeySequence(Qt::CTRL | Qt::Key_G), timelinePanel_,
                    &TimelinePanel::generate);
}

void MainWindow::openPath(const QString& path) {
    const QFileInfo info(path);
    if (info.suffix().compare("json", Qt::CaseInsensitive) == 0) {
        if (looksLikePreset(path)) {
            if (model_->addSourceFromFile(path)) addRecent(path);
        } else {
            openProject(path);
        }
        return;
    }
    openVolume(path);
}

void MainWindow::openVolume(const QString& path, bool keepCamera) {
    // The model reports failure through error(); the recent list only keeps what opened.
    auto* guard = new QObject(this);
    connect(model_, &StudioModel::volumeChanged, guard, [this, guard, path] {
        addRecent(path);
        guard->deleteLater();
    });
    connect(model_, &StudioModel::error, guard, [guard] { guard->deleteLater(); });
    model_->openVolume(path, keepCamera);
}

bool MainWindow::isModified() const { return modified_->modified(); }

void MainWindow::updateTitle() {
    QString name = QFileInfo(projectPath_).fileName();
    if (name.isEmpty()) name = QFileInfo(model_->volumePath()).fileName();
    // "[*]" is where Qt shows the modified mark.
    setWindowTitle(name.isEmpty() ? tr("tfstudio[*]") : tr("tfstudio — %1[*]").arg(name));
    setWindowModified(modified_->modified());
}

bool MainWindow::maybeSave(const QString& action) {
    if (!modified_->modified()) return true;
    UnsavedAnswer answer = UnsavedAnswer::Cancel;
    if (unsavedPrompt_) {
        answer = unsavedPrompt_(action);
    } else {
        QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                        tr("The project has unsaved changes."),
                        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
        box.setInformativeText(tr("Save them before %1?").arg(action));
        box.setDefaultButton(QMessageBox::Save);
        const int button = box.exec();
        answer = button == QMessageBox::Save      ? UnsavedAnswer::Save
                 : button == QMessageBox::Discard ? UnsavedAnswer::Discard
                                                  : UnsavedAnswer::Cancel;
    }
    switch (answer) {
        case UnsavedAnswer::Save:
            return saveCurrentProject();
        case UnsavedAnswer::Discard:
            return true;
        default:
            return false;
    }
}

bool MainWindow::saveCurrentProject() {
    QString path = projectPath_;
    if (path.isEmpty())
        path = QFileDialog::getSaveFileName(this, tr("Save project"), dialogFolder(),
                                            tr("Projects (*.json)"));
    rememberFolder(path);
    return !path.isEmpty() && saveProject(path);
}

bool MainWindow::openProject(const QString& path) {
    timeline::Animation animation;
    try {
        animation = timeline::loadProject(path.toStdString());
    } catch (const std::exception& e) {
        messages_->showError(QString::fromStdString(e.what()));
        return false;
    }
    if (!maybeSave(tr("opening %1").arg(QFileInfo(path).fileName()))) return false;
    // What still runs works for the project being closed: its results must not land in this
    // one (a merge or a comparison in flight notices by itself and drops its result).
    edit_->runner()->cancel();
    timelinePanel_->runner()->cancel();
    edit_->runner()->wait();
    timelinePanel_->runner()->wait();
    renders_->renderer()->waitForIdle();
    model_->clearDocument();
    model_->setCamera(animation.camera);
    // A lone clipping key at 0 is how the studio's own clipping was saved (toAnimation).
    std::optional<timeline::ClippingKey> clipping;
    auto& clipKeys = animation.tracks.clipping;
    if (clipKeys.size() == 1 && clipKeys[0].time == 0.0) {
        clipping = clipKeys[0];
        clipKeys.clear();
    }
    timeline_->setFromAnimation(animation);
    for (const auto& key : animation.keyframes)
        model_->addSource(key.tf, QString::fromStdString(key.label));
    const QString volume = QString::fromStdString(animation.volume.string());
    // The project's camera, set above, is the view it was saved in: the volume opens in it.
    if (QFileInfo(volume) != QFileInfo(model_->volumePath())) {
        // The clipping is in that volume's millimetres: it waits for it (opening drops any).
        auto* guard = new QObject(this);
        auto restore = [this, guard, clipping, animation] {
            if (model_->loading()) return;  // an error of something else meanwhile
            model_->disconnect(guard);
            guard->deleteLater();
            restoreView(animation);
            restoreClipping(clipping);
        };
        connect(model_, &StudioModel::volumeChanged, guard, restore);
        connect(model_, &StudioModel::error, guard, restore);
        openVolume(volume, true);
    } else {
        restoreView(animation);
        restoreClipping(clipping);
    }
    if (path != recoveryPath()) {
        projectPath_ = path;
        addRecent(path);
        modified_->markSaved();
    } else {
        projectPath_.clear();
        modified_->markSaved();
        modified_->markUnsaved();  // a recovered session is in no file yet
    }
    updateTitle();
    tabs_->setCurrentWidget(timelinePanel_);
    return true;
}

void MainWindow::restoreView(const timeline::Animation& animation) {
    // A named view's angles come from the volume's patient frame, known once it is open.
    if (!animation.view || !model_->volume()) return;
    const Volume& volume = model_->volume()->volume();
    model_->setCamera(viewCamera(volume, *animation.view, animation.camera));
    if (const std::string notice = viewFrameNotice(volume); !notice.empty())
        messages_->showInfo(QString::fromStdString(notice));
}

void MainWindow::restoreClipping(const std::optional<timeline::ClippingKey>& key) {
    if (!key) {
        model_->setClipping({});
        return;
    }
    try {
        if (!model_->volume()) throw InputError("no volume is open");
        validate(key->clipping, model_->volume()->volume(), "the project's clipping");
        model_->setClipping(key->clipping);
    } catch (const std::exception& e) {
        timeline::Tracks tracks = timeline_->tracks();
        tracks.clipping = {*key};
        timeline_->setTracks(tracks);
        messages_->showError(QString::fromStdString(e.what()) +
                             tr(" (kept on the clipping track)"));
    }
}

bool MainWindow::saveProject(const QString& path) {
    const QString target = QFileInfo(path).suffix().isEmpty() ? path + ".json" : path;
    try {
        timeline::saveProject(target.toStdString(), timeline_->toAnimation(*model_));
    } catch (const std::exception& e) {
        messages_->showError(QString::fromStdString(e.what()));
        return false;
    }
    if (target != recoveryPath()) {
        projectPath_ = target;
        addRecent(target);
        modified_->markSaved();
        updateTitle();
        statusBar()->showMessage(tr("Saved %1").arg(target), 5000);
    }
    return true;
}

QString MainWindow::recoveryPath() const {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return QDir(dir).filePath(QStringLiteral("recovery.json"));
}

bool MainWindow::autosave() {
    // A project needs a volume and two keyframes; before that there is nothing to recover.
    if (model_->volumePath().isEmpty() || timeline_->keyframes().size() < 2) return false;
    QDir().mkpath(QFileInfo(recoveryPath()).absolutePath());
    try {
        timeline::saveProject(recoveryPath().toStdString(), timeline_->toAnimation(*model_));
        return true;
    } catch (const std::exception&) {
        return false;  // an autosave that fails must not interrupt the user
    }
}

void MainWindow::offerRecovery() {
    if (QFileInfo::exists(recoveryPath()))
        messages_->showInfo(
            tr("tfstudio did not close cleanly last time: File > Recover Last "
               "Session reopens the autosaved project."));
}

void MainWindow::addRecent(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value("recentFiles").toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecent) recent.removeLast();
    settings.setValue("recentFiles", recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    for (const QString& path : recent)
        recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { openPath(path); })
            ->setToolTip(path);
    recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) openPath(url.toLocalFile());
    event->acceptProposedAction();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave(tr("quitting"))) {
        event->ignore();
        return;
    }
    edit_->runner()->cancel();
    // A clean exit leaves nothing to recover.
    QFile::remove(recoveryPath());
    event->accept();
}

}  // namespace tfs::gui
