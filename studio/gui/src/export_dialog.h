#pragma once
// The export dialog: codec, size (the named sizes of tfs/core/frame_sizes.h, 1080p first, or a
// custom width x height), fps, quality, captions and progress bar, then the export library
// writes the tweened sequence (tfs::video::exportVideo) on a worker thread with progress and
// cancel. The file appears under its name only once complete. "Save still" writes the current
// view as a PNG at the same size.
#include <QDialog>
#include <QSize>
#include <atomic>
#include <memory>

namespace tfs::video {
struct ExportSettings;
}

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
    /// A custom square size (the size preset becomes "Custom").
    void setSize(int pixels);
    void setSize(int width, int height);
    /// Chooses a named size ("1080p", ...); false for an unknown name.
    bool setSizePreset(const QString& name);
    /// The frame size an export or a still gets now.
    [[nodiscard]] QSize frameSize() const;
    /// What an export would be given now (codec, size, fps, quality, overlays); throws
    /// InputError on an unknown codec.
    [[nodiscard]] video::ExportSettings exportSettings() const;
    /// Renders the current view (target TF, camera) at frameSize() and writes it as a PNG on a
    /// worker thread: stillSaved() or failed(). False when it cannot start.
    bool saveStill(const QString& path);
    /// Starts the export (what the Export button does); false when it cannot start.
    bool startExport();
    void cancelExport();
    [[nodiscard]] bool running() const { return running_ || stillRunning_; }
    [[nodiscard]] QString lastError() const { return lastError_; }
    [[nodiscard]] QProgressBar* progressBar() const { return progress_; }
    [[nodiscard]] QComboBox* sizePresetBox() const { return sizePreset_; }
    [[nodiscard]] QSpinBox* widthBox() const { return width_; }
    [[nodiscard]] QSpinBox* heightBox() const { return height_; }
    [[nodiscard]] QDoubleSpinBox* fpsBox() const { return fps_; }

  signals:
    void exported(const QString& path);
    void stillSaved(const QString& path);
    void failed(const QString& message);

  private:
    void browse();
    void browseStill();
    void syncSizeBoxes();
    void setRunning(bool running);
    /// Keeps and shows `error`, and reports it (failed()).
    void showFailure(const QString& error);

    StudioModel* studio_;
    TimelineModel* timeline_;
    QLineEdit* path_;
    QComboBox* codec_;
    QComboBox* sizePreset_;
    QSpinBox* width_;
    QSpinBox* height_;
    QDoubleSpinBox* fps_;
    QSpinBox* crf_;
    QCheckBox* captions_;
    QCheckBox* bar_;
    QCheckBox* letters_;
    QCheckBox* scaleBar_;
    QProgressBar* progress_;
    QLabel* status_;
    QPushButton* export_;
    QPushButton* cancel_;
    QPushButton* still_;
    std::shared_ptr<std::atomic<bool>> cancelFlag_;
    bool running_ = false, stillRunning_ = false;
    QString lastError_;
};

}  // namespace tfs::gui
