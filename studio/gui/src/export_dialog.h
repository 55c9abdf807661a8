#pragma once
// The export dialog: codec, size, fps, quality, captions and progress bar, then the export
// library writes the tweened sequence (tfs::video::exportVideo) on a worker thread with
// progress and cancel. The file appears under its name only once complete.
#include <QDialog>
#include <atomic>
#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace tfs::gui {

class StudioModel;
class TimelineModel;

class ExportDialog : public QDialog {
    Q_OBJECT
  public:
    ExportDialog(StudioModel* studio, TimelineModel* timeline, QWidget* parent = nullptr);
    ~ExportDialog() override;

    void setOutputPath(const QString& path);
    void setCodec(const QString& name);  ///< "h264", "vp9", "gif", "png", ...
    void setSize(int pixels);
    /// Starts the export (what the Export button does); false when it cannot start.
    bool startExport();
    void cancelExport();
    [[nodiscard]] bool running() const { return running_; }
    [[nodiscard]] QString lastError() const { return lastError_; }
    [[nodiscard]] QProgressBar* progressBar() const { return progress_; }
    [[nodiscard]] QSpinBox* sizeBox() const { return size_; }
    [[nodiscard]] QDoubleSpinBox* fpsBox() const { return fps_; }

  signals:
    void exported(const QString& path);
    void failed(const QString& message);

  private:
    void browse();
    void setRunning(bool running);

    StudioModel* studio_;
    TimelineModel* timeline_;
    QLineEdit* path_;
    QComboBox* codec_;
    QSpinBox* size_;
    QDoubleSpinBox* fps_;
    QSpinBox* crf_;
    QCheckBox* captions_;
    QCheckBox* bar_;
    QProgressBar* progress_;
    QLabel* status_;
    QPushButton* export_;
    QPushButton* cancel_;
    std::shared_ptr<std::atomic<bool>> cancelFlag_;
    bool running_ = false;
    QString lastError_;
};

}  // namespace tfs::gui
