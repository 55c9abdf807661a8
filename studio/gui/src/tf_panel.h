#pragma once
// The TF workspace: the 1D curve editor on the target TF, ParaView preset import/export, and
// the target's image beside it. Every finished change is one undo step.
#include <QWidget>

class QLabel;
class QStackedWidget;

namespace tfs::gui {

class RenderController;
class StudioModel;
class TfCurveEditor;
class TfPointEditor;
class TfWidgetEditor;
class ViewportWidget;

class TfPanel : public QWidget {
    Q_OBJECT
  public:
    TfPanel(StudioModel* model, RenderController* renders, QWidget* parent = nullptr);

    [[nodiscard]] TfCurveEditor* editor() const { return editor_; }
    [[nodiscard]] TfWidgetEditor* widgetEditor() const { return widgets_; }
    [[nodiscard]] TfPointEditor* pointEditor() const { return points_; }
    /// Reads a preset into the target (undoable); error() on a bad file. Returns success.
    bool importPreset(const QString& path);
    /// Writes the target as a preset (atomic); error() when it cannot. Returns success.
    bool exportPreset(const QString& path);

  private:
    void syncFromModel();
    void loadHistogram();

    StudioModel* model_;
    TfCurveEditor* editor_;
    TfWidgetEditor* widgets_;
    QStackedWidget* pages_;
    TfPointEditor* points_;
    ViewportWidget* view_;
    QLabel* note_;
};

}  // namespace tfs::gui
