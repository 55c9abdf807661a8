#pragma once
// `tfstudio --screenshot DIR`: drives the window through each main view on the sample data and
// saves QWidget::grab() of each, so the user guide's pictures are the program's own.
#include <QString>
#include <functional>

namespace tfs::gui {

class MainWindow;

/// Processes events until `done` holds or `timeoutMs` passes; returns whether it held.
bool waitUntil(const std::function<bool()>& done, int timeoutMs);

/// Opens `volume` with the presets `tfA` and `tfB` as sources, runs a small fuse, adds
/// keyframes, tweens them and writes edit.png, tf-editor.png, timeline.png, message-bar.png
/// into `dir`. Returns 0 on success, 1 with a message on stderr otherwise.
int runScreenshotTour(MainWindow& window, const QString& dir, const QString& volume,
                      const QString& tfA, const QString& tfB);

}  // namespace tfs::gui
