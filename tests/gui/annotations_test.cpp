// The target view's "Letters" toggle: off by default, on it draws the library's letters at the
// edges of the shown image (R on the left of the anterior view an oriented volume opens on) and
// leaves the render in the middle untouched.
#include "tfs/render/annotations.h"

#include <QCheckBox>
#include <QPushButton>
#include <QtTest>

#include "edit_workspace.h"
#include "gui_test_support.h"
#include "render_controller.h"
#include "tfs/core/views.h"
#include "viewport_widget.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

class AnnotationsTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { isolate("annotations-test"); }
    void toggleDrawsTheLettersOverTheView();
};

namespace {

int differing(const QImage& a, const QImage& b, const QRect& r) {
    int n = 0;
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) n += a.pixel(x, y) != b.pixel(x, y);
    return n;
}

}  // namespace

void AnnotationsTest::toggleDrawsTheLettersOverTheView() {
    MainWindow window;
    window.resize(1200, 800);
    window.show();
    window.openVolume(samplePath("data/ct-head-oriented.nhdr"));
    QVERIFY(waitUntil([&] { return !window.model()->loading(); }, 60000));
    QVERIFY(window.model()->volume());
    QVERIFY(rendersIdle(window));
    ViewportWidget* view = window.editWorkspace()->viewport();
    const Volume& volume = window.model()->volume()->volume();
    // Through the render controller, as a drag does (the view buttons only set the model's
    // camera and leave the image as it was), then wait for the anterior image.
    const QImage before = view->image();
    window.renders()->setCamera(viewCamera(volume, NamedView::Anterior), false);
    QVERIFY(waitUntil([&] { return view->image() != before; }, 60000));
    QVERIFY(rendersIdle(window));
    QCOMPARE(edgeLabels(volume, view->camera()).left, std::string("R"));

    auto* toggle = window.findChild<QCheckBox*>("view-annotations");
    QVERIFY(toggle);
    QVERIFY(!toggle->isChecked());
    const QImage off = view->grab().toImage();
    toggle->setChecked(true);
    QCoreApplication::processEvents();
    const QImage on = view->grab().toImage();
    QCOMPARE(on.size(), off.size());
    const QRect r = view->imageRect();
    const int band = std::max(12, r.height() / 10);
    // R at the left middle, L at the right middle, S at the top, I at the bottom.
    QVERIFY(differing(off, on, {r.left(), r.center().y() - band, band, 2 * band}) > 5);
    QVERIFY(differing(off, on, {r.right() - band, r.center().y() - band, band, 2 * band}) > 5);
    QVERIFY(differing(off, on, {r.center().x() - band, r.top(), 2 * band, band}) > 5);
    QVERIFY(differing(off, on, {r.center().x() - band, r.bottom() - band, 2 * band, band}) > 5);
    const QRect middle = r.adjusted(r.width() / 4, r.height() / 4, -r.width() / 4, -r.height() / 4);
    QCOMPARE(differing(off, on, middle), 0);
    toggle->setChecked(false);
    QCoreApplication::processEvents();
    QCOMPARE(differing(off, view->grab().toImage(), r), 0);
}

QTEST_MAIN(AnnotationsTest)
#include "annotations_test.moc"
