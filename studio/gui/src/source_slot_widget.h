#pragma once
// One source of the editing workspace: its image with the selection tools, the operation and
// the vote (fuse) or alpha (blend). Talks to the model only; the model holds the state.
#include <QFrame>
#include <memory>
#include <optional>

#include "tfs/core/image.h"

class QComboBox;
class QLabel;
class QSlider;

namespace tfs {
class IntelligentScissors;
}

namespace tfs::gui {

class SelectionCanvas;
class StudioModel;

class SourceSlotWidget : public QFrame {
    Q_OBJECT
  public:
    SourceSlotWidget(StudioModel* model, int index, QWidget* parent = nullptr);
    ~SourceSlotWidget() override;

    /// Re-reads the slot from the model (image, mask, op, vote).
    void refresh();
    [[nodiscard]] SelectionCanvas* canvas() const { return canvas_; }
    [[nodiscard]] QSlider* voteSlider() const { return vote_; }
    [[nodiscard]] QComboBox* opBox() const { return op_; }
    /// What the last edit measured for this source (similarity, share of the screen); empty
    /// hides the line.
    void showResult(const QString& text);
    [[nodiscard]] QLabel* resultLabel() const { return result_; }

  private:
    void onRectangle(const QRect& rect, Qt::KeyboardModifiers modifiers);
    void onScissorsPoint(const QPoint& p);
    void onScissorsMove(const QPoint& p);
    void onScissorsClose();
    /// Sets the slot's mask, added to or subtracted from the current one on shift / ctrl.
    void applyMask(Mask mask, Qt::KeyboardModifiers modifiers);
    void onStroke(const std::vector<QPoint>& points, bool foreground);

    StudioModel* model_;
    int index_;
    QLabel* title_;
    SelectionCanvas* canvas_;
    QComboBox* tool_;
    QComboBox* op_;
    QSlider* vote_;
    QLabel* voteLabel_;
    QLabel* result_;
    Mask foreground_, background_;  ///< lazy-snapping strokes so far
    std::unique_ptr<IntelligentScissors> scissors_;
    const Image* scissorsImage_ = nullptr;  ///< the image scissors_ was made for
};

}  // namespace tfs::gui
