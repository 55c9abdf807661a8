// The export dialog's sizes: 1080p by default (no longer the tween's square), each named size
// of the library gives the encoder its stated width and height, a custom size follows an opened
// project, and a still of the current view comes out at the chosen size, framed like the square
// view (padded at the sides, not stretched). A GUI export and a CLI export of one project time
// their frames alike.
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include "export_dialog.h"
#include "gui_test_support.h"
#include "tfs/core/frame_sizes.h"
#include "tfs/export/pipeline.h"
#include "tfs/timeline/project.h"
#include "timeline_model.h"
#include "timeline_panel.h"
#include "tween_runner.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

namespace {

/// Columns and rows of the first and last non-black pixels.
QRect content(const QImage& image) {
    int x0 = image.width(), x1 = -1, y0 = image.height(), y1 = -1;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if ((image.pixel(x, y) & 0xffffff) != 0)
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y),
                y1 = std::max(y1, y);
    return QRect(QPoint(x0, y0), QPoint(x1, y1));
}

}  // namespace

class ExportTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void defaultIs1080p();
    void eachNamedSizeReachesTheEncoder();
    void customSizeFollowsAnOpenedProject();
    void stillIsFramedLikeTheSquareView();
    void overlaysReachTheExport();
    void guiAndCliExportsTimeFramesAlike();
    void cleanupTestCase();

  private:
    QImage still(const QString& name);

    std::unique_ptr<MainWindow> window_;
    ExportDialog* dialog_ = nullptr;
    QTemporaryDir scratch_;
};

void ExportTest::initTestCase() {
    isolate("tfstudio-export-tests");
    QVERIFY(scratch_.isValid());
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    dialog_ = window_->exportDialog();
    QVERIFY(dialog_);
}

void ExportTest::defaultIs1080p() {
    QCOMPARE(dialog_->frameSize(), QSize(1920, 1080));
    const video::ExportSettings s = dialog_->exportSettings();
    QCOMPARE(s.encoder.width, 1920);
    QCOMPARE(s.encoder.height, 1080);
    QVERIFY(!dialog_->widthBox()->isEnabled());
}

void ExportTest::eachNamedSizeReachesTheEncoder() {
    QCOMPARE(int(frameSizes().size()) + 1, dialog_->sizePresetBox()->count());  // + Custom
    for (const FrameSize& f : frameSizes()) {
        QVERIFY(dialog_->setSizePreset(QString::fromStdString(f.name)));
        const video::ExportSettings s = dialog_->exportSettings();
        QCOMPARE(s.encoder.width, f.width);
        QCOMPARE(s.encoder.height, f.height);
        QCOMPARE(dialog_->widthBox()->value(), f.width);
    }
    QCOMPARE(findFrameSize("720p")->width, 1280);
    QCOMPARE(findFrameSize("square-1080")->height, 1080);
    QCOMPARE(findFrameSize("4K")->width, 3840);
    QVERIFY(!dialog_->setSizePreset("1080i"));
    dialog_->setSize(320, 200);
    QVERIFY(dialog_->widthBox()->isEnabled());
    QCOMPARE(dialog_->exportSettings().encoder.width, 320);
    QCOMPARE(dialog_->exportSettings().encoder.height, 200);
}

void ExportTest::customSizeFollowsAnOpenedProject() {
    dialog_->setSize(320, 200);
    QVERIFY(window_->openProject(samplePath("projects/ct-skin-bone.json")));
    const int size = window_->timeline()->frameSize();
    QCOMPARE(dialog_->frameSize(), QSize(size, size));
    // A named size stays what it is.
    QVERIFY(dialog_->setSizePreset("720p"));
    QVERIFY(window_->openProject(samplePath("projects/ct-presentation.json")));
    QCOMPARE(dialog_->frameSize(), QSize(1280, 720));
    QVERIFY(rendersIdle(*window_));
}

QImage ExportTest::still(const QString& name) {
    const QString path = scratch_.filePath(name);
    QSignalSpy saved(dialog_, &ExportDialog::stillSaved);
    if (!dialog_->saveStill(path)) return {};
    if (!waitUntil([&] { return !dialog_->running(); }, 60000) || saved.count() != 1) return {};
    return QImage(path);
}

void ExportTest::stillIsFramedLikeTheSquareView() {
    QVERIFY(dialog_->setSizePreset("720p"));
    const QImage wide = still("wide.png");
    QCOMPARE(wide.size(), QSize(1280, 720));
    dialog_->setSize(720, 720);
    const QImage square = still("square.png");
    QCOMPARE(square.size(), QSize(720, 720));
    const QRect w = content(wide), s = content(square);
    QVERIFY(s.isValid());
    // The same head at the same scale, centred; the sides are background.
    QVERIFY(std::abs(w.height() - s.height()) <= 2);
    QVERIFY(std::abs(w.width() - s.width()) <= 2);
    QVERIFY(std::abs(w.center().x() - (s.center().x() + 280)) <= 2);
    QVERIFY(w.left() > 100 && w.right() < 1180);
}

// Issue 13: the orientation letters and the scale bar of `export` are in the dialog too.
void ExportTest::overlaysReachTheExport() {
    auto* letters = dialog_->findChild<QCheckBox*>("export-letters");
    auto* bar = dialog_->findChild<QCheckBox*>("export-scale-bar");
    QVERIFY(letters && bar);
    QVERIFY(!dialog_->exportSettings().overlay.annotations.any());  // off by default
    letters->setChecked(true);
    QVERIFY(dialog_->exportSettings().overlay.annotations.orientationMarker);
    QVERIFY(!dialog_->exportSettings().overlay.annotations.scaleBar);
    bar->setChecked(true);
    QVERIFY(dialog_->exportSettings().overlay.annotations.scaleBar);
    letters->setChecked(false);
    bar->setChecked(false);
}

namespace {

/// How many encoded frames each shown image lasts, in order, in a PNG-sequence export at a
/// constant rate: its timing, whatever the renders' pixels.
std::vector<int> runLengths(const QString& folder) {
    std::vector<int> runs;
    QImage last;
    for (const QString& name : QDir(folder).entryList({"frame_*.png"}, QDir::Files, QDir::Name)) {
        const QImage image(QDir(folder).filePath(name));
        if (!runs.empty() && image == last)
            ++runs.back();
        else
            runs.push_back(1);
        last = image;
    }
    return runs;
}

QString runsText(const std::vector<int>& runs) {
    QStringList out;
    for (int r : runs) out << QString::number(r);
    return out.join(' ');
}

}  // namespace

// Issue 15: the studio timed its export with a rule of its own, which differed from the
// library's when segments have different frame counts. Both programs now use
// timeline::frameDurations; here their outputs of one project are compared, holds and fisheye
// on: each tween frame must last as many encoded frames in both.
void ExportTest::guiAndCliExportsTimeFramesAlike() {
    const QString cli = qEnvironmentVariable("TFS_BINARY_DIR") + "/studio/tfstudio-cli";
    if (!QFileInfo(cli).isExecutable()) QSKIP("tfstudio-cli is not built");
    timeline::Animation project =
        timeline::loadProject(samplePath("projects/ct-presentation.json").toStdString());
    QVERIFY(project.fisheye && project.keyframes.size() == 3);
    project.segments = {{timeline::TweenMethod::Linear, 3}, {timeline::TweenMethod::Linear, 6}};
    project.width = project.height = 48;
    const QString path = scratch_.filePath("uneven.json");
    timeline::saveProject(path.toStdString(), project);

    window_->setUnsavedPrompt([](const QString&) { return MainWindow::UnsavedAnswer::Discard; });
    QVERIFY(window_->openProject(path));
    QVERIFY(waitUntil([&] { return !window_->model()->loading(); }, 60000));
    window_->timelinePanel()->generate();
    QVERIFY(waitUntil([&] { return !window_->timelinePanel()->runner()->running(); }, 60000));
    QCOMPARE(int(window_->timeline()->frames().size()), 3 + 6 + 1);
    const QString gui = scratch_.filePath("gui-frames");
    dialog_->setOutputPath(gui);
    dialog_->setCodec("png");
    dialog_->setSize(48, 48);
    QVERIFY(dialog_->startExport());
    QVERIFY(waitUntil([&] { return !dialog_->running(); }, 60000));
    QVERIFY2(dialog_->lastError().isEmpty(), qPrintable(dialog_->lastError()));

    const QString out = scratch_.filePath("cli-frames");
    QProcess process;
    process.start(cli, {"export", path, "--codec", "png", "-o", out, "-q", "--no-cache"});
    QVERIFY(process.waitForFinished(60000));
    QVERIFY2(process.exitCode() == 0, process.readAllStandardError().constData());

    const std::vector<int> shown = runLengths(gui), written = runLengths(out);
    QVERIFY2(shown == written,
             qPrintable("studio: " + runsText(shown) + "\nCLI: " + runsText(written)));
    // The comparison means something: the ten frames, the holds longer than the rest.
    QVERIFY2(shown.size() >= 8, qPrintable(runsText(shown)));
    QVERIFY2(*std::max_element(shown.begin(), shown.end()) >
                 *std::min_element(shown.begin(), shown.end()) + 5,
             qPrintable(runsText(shown)));
}

void ExportTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(ExportTest)
#include "export_test.moc"
