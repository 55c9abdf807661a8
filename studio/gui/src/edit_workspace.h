#pragma once
// The editing workspace (paper Fig. 2a): source slots with their images and selection tools,
// the target view, the Run/Cancel controls with live progress, and the history strip.
#include <QWidget>
#include <memory>
#include <vector>

#include "tfs/edit/edit.h"

class QHBoxLayout;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QSpinBox;
class QSplitter;
class QTimer;
class QVBoxLayout;

namespace tfs::gui {

class ClipHandles;
class ClippingPanel;
class EditRunner;
class RenderController;
class SourceSlotWidget;
class StudioModel;
class ViewportWidget;

class EditWorkspace : public QWidget {
    Q_OBJECT
  public:
    EditWorkspace(StudioModel* model, RenderController* renders, QWidget* parent = nullptr);

    [[nodiscard]] ViewportWidget* viewport() const { return viewport_; }
    [[nodiscard]] SourceSlotWidget* slotWidget(int index) const;
    [[nodiscard]] QPushButton* runButton() const { return run_; }
    [[nodiscard]] QPushButton* cancelButton() const { return cancel_; }
    [[nodiscard]] QProgressBar* progressBar() const { return progress_; }
    /// The line under the progress bar: the search's progress, then how and why it ended.
    [[nodiscard]] QLabel* statusLabel() const { return status_; }
    [[nodiscard]] QSpinBox* editSizeBox() const { return size_; }
    [[nodiscard]] QSpinBox* generationsBox() const { return generations_; }
    [[nodiscard]] QListWidget* historyStrip() const { return history_; }
    [[nodiscard]] EditRunner* runner() const { return runner_; }
    [[nodiscard]] const QImage& previewImage() const { return preview_; }
    [[nodiscard]] ClippingPanel* clippingPanel() const { return clipping_; }
    [[nodiscard]] ClipHandles* clipHandles() const { return handles_; }
    /// The sources' row, which scrolls when more sources are open than fit.
    [[nodiscard]] QScrollArea* sourcesScroll() const { return sourcesScroll_; }

  public slots:
    void runEdit();
    void addSourceDialog();
    /// Turns the camera to the best view by viewpoint entropy (asynchronously).
    void bestViewpoint();

  protected:
    /// A history item dropped on the workspace becomes a source.
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void rebuildSlots();
    void rebuildHistory();
    void onFinished(std::shared_ptr<const EditResult> result);
    void setRunning(bool running);
    void moveCamera(const Camera& after, const QString& text);
    /// Divides the width between the sources and the target (until the user moves the divider).
    void balanceColumns();

    StudioModel* model_;
    RenderController* renders_;
    EditRunner* runner_;
    ViewportWidget* viewport_;
    QHBoxLayout* slotsLayout_;
    QScrollArea* sourcesScroll_ = nullptr;
    QSplitter* split_ = nullptr;
    QWidget* targetBox_ = nullptr;
    QVBoxLayout* targetColumn_ = nullptr;
    bool userSplit_ = false;  ///< the user placed the divider
    QTimer* displaySettle_ = nullptr;
    std::vector<SourceSlotWidget*> slots_;
    QPushButton* run_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    QLabel* status_;
    QListWidget* history_;
    QSpinBox* size_;
    QSpinBox* generations_;
    QImage preview_;
    ClippingPanel* clipping_;
    ClipHandles* handles_;
    std::vector<EditOp> runningOps_;              ///< names the undo step and history item
    int runningGenerations_ = 0;                  ///< the generations asked for
    Camera runningCamera_;                        ///< the search's view, for its preview
    std::vector<std::vector<int>> runningSlots_;  ///< per operation and source: its slot
};

}  // namespace tfs::gui
