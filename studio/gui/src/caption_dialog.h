#pragma once
// The text and display time of one caption key: for a new caption at the playhead or for the
// selected one. OK stays disabled while the text is blank (a blank caption would show nothing).
#include <QDialog>

#include "tfs/timeline/tracks.h"

class QDialogButtonBox;
class QDoubleSpinBox;
class QLineEdit;

namespace tfs::gui {

class CaptionDialog : public QDialog {
    Q_OBJECT
  public:
    /// Starts from `key`'s text and duration.
    CaptionDialog(const QString& title, const timeline::CaptionKey& key, QWidget* parent = nullptr);

    [[nodiscard]] QString text() const;  ///< trimmed
    [[nodiscard]] double duration() const;
    [[nodiscard]] QLineEdit* textEdit() const { return text_; }
    [[nodiscard]] QDoubleSpinBox* durationBox() const { return duration_; }

  private:
    QLineEdit* text_;
    QDoubleSpinBox* duration_;
    QDialogButtonBox* buttons_;
};

}  // namespace tfs::gui
