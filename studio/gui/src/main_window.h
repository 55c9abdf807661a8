#pragma once
// The studio window: menus and shortcuts, the message bar, the workspaces (edit, TF, timeline,
// comparison), drag-and-drop of volumes, TFs and projects, recent files, autosave, and the
// question before unsaved changes are lost.
#include <QMainWindow>
#include <functional>
#include <optional>

#include "tfs/timeline/project.h"
#include "tfs/timeline/tracks.h"

class QMenu;
class QTabWidget;
class QTimer;

namespace tfs::gui {

class ComparisonPanel;
class EditWorkspace;
class ExportDialog;
class MessageBar;
class ModifiedTracker;
class RenderController;
class StudioModel;
class TfPanel;
class TimelineModel;
class TimelinePanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    [[nodiscard]] StudioModel* model() const { return model_; }
    [[nodiscard]] TimelineModel* timeline() const { return timeline_; }
    [[nodiscard]] RenderController* renders() const { return renders_; }
    [[nodiscard]] MessageBar* messageBar() const { return messages_; }
    [[nodiscard]] EditWorkspace* editWorkspace() const { return edit_; }
    [[nodiscard]] TfPanel* tfPanel() const { return tfPanel_; }
    [[nodiscard]] TimelinePanel* timelinePanel() const { return timelinePanel_; }
    [[nodiscard]] QTabWidget* tabs() const { return tabs_; }
    [[nodiscard]] ComparisonPanel* comparisonPanel() const { return comparison_; }

    enum class UnsavedAnswer { Save, Discard, Cancel };
    /// Asked before unsaved changes would be lost; `action` names what would lose them
    /// ("opening x.json", "quitting"). The default shows a Save / Discard / Cancel box; tests
    /// answer it themselves.
    using UnsavedPrompt = std::function<UnsavedAnswer(const QString& action)>;
    void setUnsavedPrompt(UnsavedPrompt prompt) { unsavedPrompt_ = std::move(prompt); }
    /// The document differs from its project file.
    [[nodiscard]] bool isModified() const;

    /// Opens what the file is: a volume, a TF preset (as a source) or a project (.tfsproj or a
    /// project JSON). Errors go to the message bar; the current state stays.
    void openPath(const QString& path);
    /// Opens a volume on its standard view, or (`keepCamera`, for a project) in the current one.
    void openVolume(const QString& path, bool keepCamera = false);
    /// Replaces the open project (its sources, history and undo steps too), asking first when
    /// there are unsaved changes. Returns success; errors, or Cancel, leave the project as it was.
    bool openProject(const QString& path);
    /// Writes the project, adding ".json" to a name without an extension (so that it opens
    /// again as a project). Returns success; errors go to the message bar.
    bool saveProject(const QString& path);
    /// The project file last opened or saved (empty before either).
    [[nodiscard]] QString projectPath() const { return projectPath_; }
    /// The project autosave writes every few minutes (and on demand, e.g. in tests).
    [[nodiscard]] QString recoveryPath() const;
    bool autosave();
    /// The export dialog (made on first use); nullptr when built without the export library.
    ExportDialog* exportDialog();

  protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

  private:
    void buildMenus();
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void offerRecovery();
    /// Saves to the project's file, asking for one when there is none; false when not saved.
    bool saveCurrentProject();
    /// True when it is fine to go on with `action` (nothing unsaved, saved, or discarded).
    bool maybeSave(const QString& action);
    void updateTitle();
    /// Gives the open volume a project's own clipping (the lone clipping key at 0 that
    /// TimelineModel::toAnimation writes for it); none: unclipped. One the volume refuses stays
    /// on the clipping track, named in the message bar.
    /// The project's camera given as a named view, resolved on the open volume.
    void restoreView(const timeline::Animation& animation);
    void restoreClipping(const std::optional<timeline::ClippingKey>& key);

    StudioModel* model_;
    TimelineModel* timeline_;
    RenderController* renders_;
    MessageBar* messages_;
    QTabWidget* tabs_;
    EditWorkspace* edit_;
    TfPanel* tfPanel_;
    TimelinePanel* timelinePanel_;
    ComparisonPanel* comparison_;
    QMenu* recentMenu_ = nullptr;
    QTimer* autosaveTimer_;
    ModifiedTracker* modified_;
    UnsavedPrompt unsavedPrompt_;
    QString projectPath_;
    ExportDialog* exportDialog_ = nullptr;
};

}  // namespace tfs::gui
