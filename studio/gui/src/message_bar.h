#pragma once
// An inline message bar above the workspace: errors stay until dismissed, never a modal box
// (a modal box would stall tests under the offscreen platform and hide the state behind it).
#include <QFrame>

class QLabel;

namespace tfs::gui {

class MessageBar : public QFrame {
    Q_OBJECT
  public:
    enum class Kind { Info, Error };
    explicit MessageBar(QWidget* parent = nullptr);

    void show(const QString& text, Kind kind);
    void showError(const QString& text) { show(text, Kind::Error); }
    void showInfo(const QString& text) { show(text, Kind::Info); }
    [[nodiscard]] QString text() const;
    [[nodiscard]] Kind kind() const { return kind_; }

  private:
    QLabel* label_;
    Kind kind_ = Kind::Info;
};

}  // namespace tfs::gui
