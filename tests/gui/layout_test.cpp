// The window at the sizes people use: nothing clipped at the default size and at 1280x720 (each
// visible label gets the room its text asks for, each table header section fits its title),
// the window shrinks to 600 px high, the viewport renders at the size it is shown at, and two
// source images fill their columns without a scroll bar.
// File dialogs open in the last folder used, else the samples. TFS_LAYOUT_SHOTS=DIR saves each tab
// at each size there, to look at.
#include <QDir>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>

#include "edit_workspace.h"
#include "file_folders.h"
#include "gui_test_support.h"
#include "selection_canvas.h"
#include "source_slot_widget.h"
#include "viewport_widget.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

class LayoutTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void nothingIsClipped_data();
    void nothingIsClipped();
    void windowShrinksTo600High();
    void sourceImagesFillTheirColumns_data();
    void sourceImagesFillTheirColumns();
    void viewportRendersAtItsShownSize();
    void fileDialogsOpenInTheLastFolder();
    void cleanupTestCase();

  private:
    /// The clipped labels and header sections of the current tab, one line each.
    QStringList clipped() const;

    std::unique_ptr<MainWindow> window_;
};

void LayoutTest::initTestCase() {
    isolate("tfstudio-layout-tests");
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    // Two sources and a timeline, as in daily use.
    StudioModel* model = window_->model();
    QVERIFY(model->addSourceFromFile(samplePath("tf/ct-skin.json")));
    QVERIFY(model->addSourceFromFile(samplePath("tf/ct-bone.json")));
    QVERIFY(rendersIdle(*window_));
}

QStringList LayoutTest::clipped() const {
    QStringList out;
    QWidget* page = window_->tabs()->currentWidget();
    for (QLabel* label : page->findChildren<QLabel*>()) {
        if (!label->isVisibleTo(window_.get()) || label->text().isEmpty()) continue;
        // Word-wrapped labels and those told to ignore their text's width take what they get.
        if (label->wordWrap() || label->sizePolicy().horizontalPolicy() == QSizePolicy::Ignored)
            continue;
        const QSize want = label->minimumSizeHint();
        if (label->width() < want.width() || label->height() < want.height())
            out << QString("label '%1': %2x%3 < %4x%5")
                       .arg(label->text().left(40))
                       .arg(label->width())
                       .arg(label->height())
                       .arg(want.width())
                       .arg(want.height());
    }
    for (QTableView* table : page->findChildren<QTableView*>()) {
        if (!table->isVisibleTo(window_.get())) continue;
        QHeaderView* header = table->horizontalHeader();
        // Every column in view: no title hidden behind a horizontal scroll bar.
        if (header->length() > table->viewport()->width())
            out << QString("table '%1': columns %2 px in %3 px")
                       .arg(table->model()->headerData(0, Qt::Horizontal).toString())
                       .arg(header->length())
                       .arg(table->viewport()->width());
        for (int i = 0; i < header->count(); ++i) {
            const int want = header->sectionSizeHint(i);
            if (header->sectionSize(i) < want)
                out << QString("header '%1': %2 < %3")
                           .arg(table->model()->headerData(i, Qt::Horizontal).toString())
                           .arg(header->sectionSize(i))
                           .arg(want);
        }
    }
    return out;
}

void LayoutTest::nothingIsClipped_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("default 1200x800") << QSize(1200, 800);
    QTest::newRow("1280x720") << QSize(1280, 720);
    QTest::newRow("1600x1000") << QSize(1600, 1000);
    QTest::newRow("640x600") << QSize(640, 600);
}

void LayoutTest::nothingIsClipped() {
    QFETCH(QSize, size);
    window_->resize(size);
    const QString shots = qEnvironmentVariable("TFS_LAYOUT_SHOTS");
    QStringList problems;
    for (int t = 0; t < window_->tabs()->count(); ++t) {
        window_->tabs()->setCurrentIndex(t);
        QTest::qWait(300);
        QVERIFY(rendersIdle(*window_));
        QCoreApplication::processEvents();
        for (const QString& p : clipped()) problems << window_->tabs()->tabText(t) + ": " + p;
        if (!shots.isEmpty())
            window_->grab().save(QDir(shots).filePath(
                QString("%1x%2-tab%3.png").arg(size.width()).arg(size.height()).arg(t)));
    }
    window_->tabs()->setCurrentIndex(0);
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("\n")));
}

void LayoutTest::windowShrinksTo600High() {
    QStringList tabs;  // which tab holds the window up, when one does
    for (int t = 0; t < window_->tabs()->count(); ++t) {
        const QSize m = window_->tabs()->widget(t)->minimumSizeHint();
        tabs << QString("%1 %2x%3").arg(window_->tabs()->tabText(t)).arg(m.width()).arg(m.height());
    }
    const QSize least = window_->minimumSizeHint();
    QVERIFY2(least.height() <= 600 && least.width() <= 640,
             qPrintable(QString("window %1x%2; tabs: %3")
                            .arg(least.width())
                            .arg(least.height())
                            .arg(tabs.join(", "))));
    window_->resize(1000, 600);
    QCoreApplication::processEvents();
    QCOMPARE(window_->height(), 600);
}

void LayoutTest::sourceImagesFillTheirColumns_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1280x720") << QSize(1280, 720);
    QTest::newRow("1600x1000") << QSize(1600, 1000);
}

void LayoutTest::sourceImagesFillTheirColumns() {
    QFETCH(QSize, size);
    window_->resize(size);
    window_->tabs()->setCurrentIndex(0);
    QTest::qWait(300);
    QVERIFY(rendersIdle(*window_));
    EditWorkspace* edit = window_->editWorkspace();
    QScrollArea* scroll = edit->sourcesScroll();
    QVERIFY(!scroll->horizontalScrollBar()->isVisible());
    QVERIFY(!scroll->verticalScrollBar()->isVisible());
    // Squares in tall, narrow columns showed a third to a half of the column's height; the
    // target's column gives up the width its square image does not use.
    const int column = scroll->viewport()->height();
    for (int i = 0; i < 2; ++i) {
        SelectionCanvas* canvas = edit->slotWidget(i)->canvas();
        const QRect shown = canvas->imageRect();
        QCOMPARE(shown.width(), shown.height());
        QVERIFY2(shown.height() >= 0.65 * column,
                 qPrintable(QString("source %1: %2 px in a column %3 px high")
                                .arg(i)
                                .arg(shown.height())
                                .arg(column)));
        QVERIFY(canvas->visibleRegion().boundingRect().contains(shown));
    }
    window_->resize(1200, 800);
}

void LayoutTest::viewportRendersAtItsShownSize() {
    window_->resize(1600, 1000);
    window_->tabs()->setCurrentIndex(0);
    QTest::qWait(400);  // the viewport renders once the size has settled
    QVERIFY(rendersIdle(*window_));
    ViewportWidget* viewport = window_->editWorkspace()->viewport();
    const int shown = viewport->imageRect().width();
    const int rendered = window_->renders()->viewportImage().width();
    // Sharp where it is shown (within 10 %), but capped: not beyond 1024 px.
    QVERIFY2(rendered >= std::min(1024, int(shown * 0.9)) && rendered <= 1024,
             qPrintable(QString("%1 rendered, %2 shown").arg(rendered).arg(shown)));
    window_->resize(1200, 800);
}

void LayoutTest::fileDialogsOpenInTheLastFolder() {
    QSettings().remove("files/last-folder");
    QCOMPARE(QDir(dialogFolder()).canonicalPath(), QDir(sourceDir() + "/samples").canonicalPath());
    QTemporaryDir chosen;
    rememberFolder(chosen.filePath("head.json"));
    QCOMPARE(dialogFolder(), chosen.path());
    QVERIFY(QSettings().value("files/last-folder").toString() == chosen.path());
    chosen.remove();  // a folder since removed: back to the samples
    QCOMPARE(QDir(dialogFolder()).canonicalPath(), QDir(sourceDir() + "/samples").canonicalPath());
}

void LayoutTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(LayoutTest)
#include "layout_test.moc"
