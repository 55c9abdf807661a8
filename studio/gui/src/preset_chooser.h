#pragma once
// The built-in presets (tfs/tf/presets.h) as a list with a thumbnail of each on the open
// volume from the current camera; choosing one makes it the target TF (one undo step).
#include <QComboBox>

#include "tfs/core/camera.h"

namespace tfs::gui {

class StudioModel;

class PresetChooser : public QComboBox {
    Q_OBJECT
  public:
    PresetChooser(StudioModel* model, QWidget* parent = nullptr);

    /// Makes the named preset the target (undoable, in the history). False for an unknown name
    /// or when no volume is open.
    bool choose(const QString& name);
    /// Thumbnails rendered for the volume and camera of the last request.
    [[nodiscard]] bool thumbnailsReady() const { return ready_; }

    void showPopup() override;

  signals:
    void thumbnailsRendered();

  private:
    /// Renders every preset's thumbnail on a worker thread (the newest request wins).
    void renderThumbnails();

    StudioModel* model_;
    quint64 request_ = 0;
    Camera rendered_;  ///< the view of the thumbnails
    bool ready_ = false;
};

}  // namespace tfs::gui
