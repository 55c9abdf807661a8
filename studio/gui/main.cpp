// tfstudio: the desktop studio. `tfstudio [FILE...]` opens volumes, TF presets or projects;
// `tfstudio --screenshot DIR` writes the user guide's screenshots from the sample data.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QStandardPaths>

#include "main_window.h"
#include "screenshot_tour.h"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("tfstudio");
    QApplication::setApplicationName("tfstudio");
    QApplication::setApplicationVersion(TFS_VERSION);
    QCommandLineParser parser;
    parser.setApplicationDescription("Focus+context animations by editing rendered images");
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption screenshot("screenshot", "Write the user guide's screenshots into DIR.",
                                  "DIR");
    QCommandLineOption samples("samples", "Sample folder for --screenshot (default: samples/).",
                               "DIR", TFS_SAMPLES_DIR);
    parser.addOption(screenshot);
    parser.addOption(samples);
    parser.addPositionalArgument("files", "Volumes, TF presets or projects to open.");
    parser.process(app);

    // The tour must neither read nor change the user's recent files and recovery file.
    if (parser.isSet(screenshot)) QStandardPaths::setTestModeEnabled(true);
    tfs::gui::MainWindow window;
    if (parser.isSet(screenshot)) {
        const QDir s(parser.value(samples));
        return tfs::gui::runScreenshotTour(
            window, parser.value(screenshot), s.filePath("data/ct-head.nhdr"),
            s.filePath("tf/ct-skin.json"), s.filePath("tf/ct-bone.json"));
    }
    window.show();
    for (const QString& file : parser.positionalArguments()) window.openPath(file);
    return app.exec();
}
