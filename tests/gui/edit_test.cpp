// The editing workspace's settings as a user meets them: a new edit size keeps the selections
// (scaled, and the next edit runs), and a search the stall rule ends early says so, with a
// progress bar that ends at the generations it ran. The source images and the search's preview
// are drawn at the size they are shown at, while the selection stays in edit-size pixels.
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QSpinBox>
#include <QtTest>

#include "edit_runner.h"
#include "edit_workspace.h"
#include "gui_test_support.h"
#include "message_bar.h"
#include "render_controller.h"
#include "selection_canvas.h"
#include "source_slot_widget.h"
#include "tfs/core/mask_ops.h"
#include "viewport_widget.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

class EditTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void changingTheEditSizeKeepsTheSelections();
    void earlyConvergenceIsExplained();
    void aSearchToItsLimitSaysSo();
    void historyNamesEachEditWithAThumbnail();
    void sourcesAreSharpAndSelectedAtTheEditSize();
    void searchPreviewIsRenderedAtTheViewportSize();
    void cleanupTestCase();

  private:
    /// Runs the current edit to its end; the result, or nullptr when it failed.
    std::shared_ptr<const EditResult> runToEnd();

    std::unique_ptr<MainWindow> window_;
};

void EditTest::initTestCase() {
    isolate("tfstudio-edit-tests");
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    window_->setUnsavedPrompt([](const QString&) { return MainWindow::UnsavedAnswer::Discard; });
    StudioModel* model = window_->model();
    model->setEditSize(96);
    model->editSettings().population = 8;
    QVERIFY(model->addSourceFromFile(samplePath("tf/ct-skin.json")));
    QVERIFY(model->addSourceFromFile(samplePath("tf/ct-bone.json")));
    QVERIFY(rendersIdle(*window_));
    QCOMPARE(model->sources()[1].image->width, 96);
}

std::shared_ptr<const EditResult> EditTest::runToEnd() {
    EditWorkspace* edit = window_->editWorkspace();
    std::shared_ptr<const EditResult> result;
    const QMetaObject::Connection c =
        connect(edit->runner(), &EditRunner::finished, this,
                [&result](std::shared_ptr<const EditResult> r) { result = std::move(r); });
    edit->runEdit();
    waitUntil([&] { return !edit->runner()->running(); }, 60000);
    disconnect(c);
    return result;
}

void EditTest::changingTheEditSizeKeepsTheSelections() {
    StudioModel* model = window_->model();
    EditWorkspace* edit = window_->editWorkspace();
    const Mask drawn = rectangleMask(96, 96, {24, 19, 48, 29});  // the upper skull on bone
    model->setSourceMask(1, drawn);

    edit->editSizeBox()->setValue(128);
    QCOMPARE(model->editSettings().size, 128);
    QVERIFY(model->sources()[1].mask.has_value());
    QCOMPARE(model->sources()[1].mask->width, 128);
    QCOMPARE(model->sources()[1].mask->values, resizeMask(drawn, 128, 128).values);
    QVERIFY(!model->sources()[0].mask);  // no selection stays no selection
    // The sources re-render at the new size and the selection stays on them.
    QVERIFY(rendersIdle(*window_));
    QCOMPARE(model->sources()[1].image->width, 128);
    QVERIFY(model->sources()[1].mask.has_value());
    QCOMPARE(model->sources()[1].mask->values, resizeMask(drawn, 128, 128).values);

    // The next edit runs on the kept selection.
    model->editSettings().generations = 3;
    window_->messageBar()->hide();
    const auto result = runToEnd();
    QVERIFY2(result, qPrintable(window_->messageBar()->text()));
    QCOMPARE(result->image.width, 128);

    // Stepping through sizes does not wear the selection down: back at 96 it is as drawn.
    edit->editSizeBox()->setValue(64);
    edit->editSizeBox()->setValue(96);
    QVERIFY(rendersIdle(*window_));
    QCOMPARE(model->sources()[1].mask->values, drawn.values);
}

void EditTest::earlyConvergenceIsExplained() {
    StudioModel* model = window_->model();
    EditWorkspace* edit = window_->editWorkspace();
    const int asked = 200;
    edit->generationsBox()->setValue(asked);
    model->editSettings().stallGenerations = 2;  // stops after 2 generations without progress
    const auto result = runToEnd();
    QVERIFY2(result, qPrintable(window_->messageBar()->text()));
    QVERIFY2(result->generations < asked, qPrintable(QString::number(result->generations)));
    const QString status = edit->statusLabel()->text();
    QVERIFY2(
        status.startsWith(
            QString("converged after %1 of %2 generations").arg(result->generations).arg(asked)),
        qPrintable(status));
    // ...with the engine's reason.
    const QString reason = QString::fromStdString(result->stopReason).section(": ", 1);
    QVERIFY2(!reason.isEmpty() && status.contains(reason), qPrintable(status));
    QCOMPARE(edit->progressBar()->maximum(), result->generations);
    QCOMPARE(edit->progressBar()->value(), result->generations);
    QVERIFY2(edit->progressBar()->text().contains("converged"),
             qPrintable(edit->progressBar()->text()));
}

void EditTest::aSearchToItsLimitSaysSo() {
    StudioModel* model = window_->model();
    EditWorkspace* edit = window_->editWorkspace();
    edit->generationsBox()->setValue(3);
    model->editSettings().stallGenerations = 0;
    const auto result = runToEnd();
    QVERIFY2(result, qPrintable(window_->messageBar()->text()));
    QCOMPARE(result->generations, 3);
    const QString status = edit->statusLabel()->text();
    QVERIFY2(status.startsWith("3 of 3 generations"), qPrintable(status));
    QCOMPARE(edit->progressBar()->maximum(), 3);
    QCOMPARE(edit->progressBar()->value(), 3);
    QVERIFY(!edit->progressBar()->text().contains("converged"));
}

void EditTest::historyNamesEachEditWithAThumbnail() {
    StudioModel* model = window_->model();
    EditWorkspace* edit = window_->editWorkspace();
    QVERIFY(rendersIdle(*window_));
    const auto& history = model->history();
    QVERIFY(history.size() >= 4);  // two sources and the edits run above
    QCOMPARE(edit->historyStrip()->count(), int(history.size()));
    for (int i = 0; i < int(history.size()); ++i) {
        QListWidgetItem* item = edit->historyStrip()->item(i);
        QCOMPARE(item->text(), history[i].label);
        QVERIFY2(!history[i].thumbnail.isNull(), qPrintable(history[i].label));
        QVERIFY(!item->icon().isNull());
    }
    // An edit is named by what it did, not "Edit (fuse)": the operation and the source's vote.
    const QString last = history.back().label;
    QVERIFY2(last.startsWith("fuse ") && last.contains("ct-bone") && last.contains(" s)"),
             qPrintable(last));
}

void EditTest::sourcesAreSharpAndSelectedAtTheEditSize() {
    StudioModel* model = window_->model();
    EditWorkspace* edit = window_->editWorkspace();
    window_->resize(1600, 1000);
    const int n = model->editSettings().size;
    SelectionCanvas* canvas = edit->slotWidget(0)->canvas();
    // The display copies follow once the new size has settled.
    QVERIFY(waitUntil(
        [&] {
            return !window_->renders()->renderer()->busy() &&
                   canvas->shownImage().width() >= canvas->imageRect().width();
        },
        20000));
    const QRect r = canvas->imageRect();
    QVERIFY2(r.width() > 2 * n, qPrintable(QString::number(r.width())));
    QCOMPARE(canvas->shownImage().size(), QSize(r.width(), r.height()));
    QCOMPARE(model->sources()[0].image->width, n);  // what the search scores stays small

    // A drag over the middle half of the shown image selects the middle half of the edit-size
    // image's pixels.
    const QPoint from = r.topLeft() + QPoint(r.width() / 4, r.height() / 4);
    const QPoint to = r.topLeft() + QPoint(3 * r.width() / 4, 3 * r.height() / 4);
    QTest::mousePress(canvas, Qt::LeftButton, {}, from);
    QTest::mouseMove(canvas, to);
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, to);
    QVERIFY(model->sources()[0].mask.has_value());
    const Mask& mask = *model->sources()[0].mask;
    QCOMPARE(mask.width, n);
    QCOMPARE(mask.height, n);
    int left = n, right = -1, top = n, bottom = -1;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            if (mask.values[std::size_t(y) * n + x] > 0) {
                left = std::min(left, x), right = std::max(right, x);
                top = std::min(top, y), bottom = std::max(bottom, y);
            }
    for (auto [got, want] : {std::pair{left, n / 4}, std::pair{top, n / 4},
                             std::pair{right, 3 * n / 4}, std::pair{bottom, 3 * n / 4}})
        QVERIFY2(std::abs(got - want) <= 1, qPrintable(QString("box %1,%2 - %3,%4 at %5 px")
                                                           .arg(left)
                                                           .arg(top)
                                                           .arg(right)
                                                           .arg(bottom)
                                                           .arg(n)));
    model->setSourceMask(0, std::nullopt);
}

void EditTest::searchPreviewIsRenderedAtTheViewportSize() {
    StudioModel* model = window_->model();
    EditWorkspace* edit = window_->editWorkspace();
    QVERIFY(rendersIdle(*window_));
    const int n = model->editSettings().size;
    model->setSourceMask(1, rectangleMask(n, n, {n / 4, n / 5, n / 2, n / 3}));
    edit->generationsBox()->setValue(1000);
    model->editSettings().population = 40;  // some seconds of search
    model->editSettings().stallGenerations = 0;
    edit->runEdit();
    QVERIFY(edit->runner()->running());
    // The first preview comes with the first best TF; the search runs for seconds.
    const bool previewed = waitUntil(
        [&] { return !edit->previewImage().isNull() || !edit->runner()->running(); }, 60000);
    const QImage preview = edit->previewImage();
    const bool stillRunning = edit->runner()->running();
    edit->runner()->cancel();
    edit->runner()->wait();
    QVERIFY2(previewed && stillRunning, qPrintable(edit->statusLabel()->text()));
    const int full = window_->renders()->fullViewportSize();
    QCOMPARE(preview.width(), full);
    QVERIFY2(
        full > model->editSettings().size && full >= 0.9 * edit->viewport()->imageRect().width(),
        qPrintable(QString("preview %1 px, viewport %2 px, edit size %3")
                       .arg(full)
                       .arg(edit->viewport()->imageRect().width())
                       .arg(model->editSettings().size)));
    window_->resize(1200, 800);
}

void EditTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(EditTest)
#include "edit_test.moc"
