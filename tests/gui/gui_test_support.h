#pragma once
// What the GUI test suites share: the sample data, a window on the sample CT head, and waits
// for the background work.
#include <QCoreApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QString>
#include <memory>

#include "async_renderer.h"
#include "main_window.h"
#include "render_controller.h"
#include "screenshot_tour.h"
#include "studio_model.h"
#include "timeline_panel.h"

namespace tfs::gui::testing {

inline QString sourceDir() {
    const QByteArray env = qgetenv("TFS_SOURCE_DIR");
    return env.isEmpty() ? QString(TFS_DEFAULT_SOURCE_DIR) : QString::fromLocal8Bit(env);
}

inline QString samplePath(const QString& relative) { return sourceDir() + "/samples/" + relative; }

/// Settings and data folders in test mode under a name of the suite's own, so that suites
/// running at once do not share recent files or the recovery file.
inline void isolate(const char* suite) {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tfstudio-tests");
    QCoreApplication::setApplicationName(suite);
    QSettings().clear();
}

inline bool rendersIdle(MainWindow& w) {
    return waitUntil(
        [&] {
            return !w.renders()->renderer()->busy() &&
                   !w.timelinePanel()->thumbnailRenderer()->busy();
        },
        60000);
}

/// A shown window with the sample CT head open (nullptr when it did not open).
inline std::unique_ptr<MainWindow> windowOnSampleVolume() {
    auto window = std::make_unique<MainWindow>();
    window->resize(1200, 800);
    window->show();
    window->openVolume(samplePath("data/ct-head.nhdr"));
    if (!waitUntil([&] { return !window->model()->loading(); }, 60000) ||
        !window->model()->volume())
        return nullptr;
    // The viewport renders at its shown size once the window's size has settled.
    waitUntil([] { return false; }, 300);
    if (!rendersIdle(*window)) return nullptr;
    return window;
}

}  // namespace tfs::gui::testing
