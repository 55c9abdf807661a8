#pragma once
// The studio window: menus and shortcuts, the message bar, the three workspaces (edit, TF,
// timeline), drag-and-drop of volumes, TFs and projects, recent files and autosave.
#include <QMainWindow>

class QMenu;
class QTabWidget;
class QTimer;

namespace tfs::gui {

class ComparisonPanel;
class EditWorkspace;
class ExportDialog;
class MessageBar;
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

    /// Opens what the file is: a volume, a TF preset (as a source) or a project (.tfsproj or a
    /// project JSON). Errors go to the message bar; the current state stays.
    void openPath(const QString& path);
    void openVolume(const QString& path);
    /// Returns success; errors go to the message bar and leave the project as it was.
    bool openProject(const QString& path);
    bool saveProject(const QString& path);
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
    QString projectPath_;
    ExportDialog* exportDialog_ = nullptr;
};

}  // namespace tfs::gui
