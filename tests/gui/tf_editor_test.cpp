// The 1D TF editor on the sample CT: a value axis in Hounsfield units with round ticks, points
// typed in by number (one undo step each), the window of values shown, the readout under the
// cursor, and no handle cut off at the plot's ends.
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QtTest>
#include <cmath>

#include "gui_test_support.h"
#include "tf_curve_editor.h"
#include "tf_panel.h"
#include "tf_point_editor.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

class TfEditorTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void valueAxisIsInHounsfieldUnitsWithRoundTicks();
    void typedValuesLandInTheTarget();
    void windowNarrowsTheValuesShown();
    void readoutFollowsTheCursor();
    void endPointsAreWhole();
    void cleanupTestCase();

  private:
    const TransferFunction1D& target() const {
        return std::get<TransferFunction1D>(*window_->model()->targetTf());
    }
    std::unique_ptr<MainWindow> window_;
    TfCurveEditor* editor_ = nullptr;
    TfPointEditor* points_ = nullptr;
};

void TfEditorTest::initTestCase() {
    isolate("tfstudio-tf-editor-tests");
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    window_->tabs()->setCurrentWidget(window_->tfPanel());
    editor_ = window_->tfPanel()->editor();
    points_ = window_->tfPanel()->pointEditor();
    QVERIFY(waitUntil([&] { return editor_->hasHistogram(); }, 60000));
    QVERIFY(window_->model()->targetTf().has_value());
    QVERIFY(std::holds_alternative<TransferFunction1D>(*window_->model()->targetTf()));
}

void TfEditorTest::valueAxisIsInHounsfieldUnitsWithRoundTicks() {
    QCOMPARE(editor_->unit(), QString("HU"));
    // The sample CT holds air (about -1000 HU) to bone (well above 1000 HU).
    QVERIFY(editor_->dataLow() < -900);
    QVERIFY(editor_->dataHigh() > 1000);
    const auto ticks = editor_->valueTicks();
    QVERIFY(ticks.size() >= 3);
    const double step = ticks[1] - ticks[0];
    const double power = std::pow(10.0, std::floor(std::log10(step)));
    const double mantissa = step / power;
    QVERIFY(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
            std::abs(mantissa - 5) < 1e-9);
    const QRectF a = editor_->curveArea();
    for (double t : ticks) {
        QVERIFY(t >= editor_->rangeLow() && t <= editor_->rangeHigh());
        QVERIFY(std::abs(std::remainder(t, step)) < 1e-6 * step);
    }
    // Far enough apart for their labels.
    QVERIFY(step / (editor_->rangeHigh() - editor_->rangeLow()) * a.width() >= 70.0);
    QVERIFY(std::find(ticks.begin(), ticks.end(), 0.0) != ticks.end());  // 0 HU: water
    QCOMPARE(TfCurveEditor::tickLabel(-1000), QString("-1000"));
    QCOMPARE(TfCurveEditor::tickLabel(0.5), QString("0.5"));
    QVERIFY(points_->valueBox()->suffix().contains("HU"));
}

void TfEditorTest::typedValuesLandInTheTarget() {
    QVERIFY(target().opacity.size() >= 3);
    StudioModel* model = window_->model();
    // A click on a point selects it; the boxes show its numbers.
    QTest::mouseClick(editor_, Qt::LeftButton, {}, editor_->opacityPos(1).toPoint());
    QCOMPARE(editor_->selectedPoint(), 1);
    QVERIFY(points_->valueBox()->isEnabled());
    QCOMPARE(points_->valueBox()->value(), std::round(target().opacity[1].x * 10) / 10);
    const TransferFunction1D before = target();
    const int steps = model->undoStack()->index();
    const double between = (before.opacity[0].x + before.opacity[2].x) / 2;
    const double typed = std::round(between * 10) / 10;
    points_->valueBox()->setValue(typed);
    QCOMPARE(target().opacity[1].x, typed);
    // The history names the change, in the axis's units.
    QCOMPARE(model->history().back().label, QString("point 2 to %1 HU, %2")
                                                .arg(typed, 0, 'f', std::abs(typed) >= 100 ? 0 : 1)
                                                .arg(before.opacity[1].alpha, 0, 'f', 2));
    points_->opacityBox()->setValue(0.375);
    QCOMPARE(target().opacity[1].alpha, 0.375);
    QCOMPARE(model->undoStack()->index(), steps + 2);
    // A value past a neighbour stops at it: points keep their order.
    points_->valueBox()->setValue(before.opacity[2].x + 500);
    QCOMPARE(target().opacity[1].x, before.opacity[2].x);
    for (int i = 0; i < 3; ++i) model->undoStack()->undo();
    QCOMPARE(target().opacity[1].x, before.opacity[1].x);
    QCOMPARE(target().opacity[1].alpha, before.opacity[1].alpha);
    // Nothing selected: the boxes are off.
    editor_->selectPoint(-1);
    QVERIFY(!points_->valueBox()->isEnabled());
}

void TfEditorTest::windowNarrowsTheValuesShown() {
    const TransferFunction1D before = target();
    points_->windowLowBox()->setValue(-200);
    points_->windowHighBox()->setValue(600);
    QCOMPARE(editor_->rangeLow(), -200.0);
    QCOMPARE(editor_->rangeHigh(), 600.0);
    QCOMPARE(points_->windowLabel()->text(), QString("W 800 / L 200"));
    // Ticks follow the window; the TF does not change.
    QVERIFY(editor_->valueTicks().front() >= -200 && editor_->valueTicks().back() <= 600);
    QCOMPARE(target().opacity.size(), before.opacity.size());
    QCOMPARE(target().opacity[1].x, before.opacity[1].x);
    // 200 HU, the window's level, is the middle of the plot.
    const QRectF a = editor_->curveArea();
    QTest::mouseMove(editor_, QPoint(int(a.center().x()), int(a.center().y())));
    QVERIFY2(editor_->readout().startsWith("20"), qPrintable(editor_->readout()));
    // An empty window is refused.
    points_->windowHighBox()->setValue(-300);
    QCOMPARE(editor_->rangeHigh(), 600.0);
    points_->findChild<QPushButton*>()->click();  // Fit data: the data and every point
    QVERIFY(editor_->rangeLow() <= editor_->dataLow());
    QVERIFY(editor_->rangeHigh() >= editor_->dataHigh());
    for (const OpacityPoint& o : target().opacity)
        QVERIFY(o.x >= editor_->rangeLow() && o.x <= editor_->rangeHigh());
    for (const ColorPoint& c : target().color)
        QVERIFY(c.x >= editor_->rangeLow() && c.x <= editor_->rangeHigh());
    // A fitted window follows a new TF whose points lie beyond the data (presets reach 3071 HU).
    TransferFunction1D wide = target();
    wide.opacity.back().x = editor_->dataHigh() + 500;
    editor_->setTf(wide);
    QCOMPARE(editor_->rangeHigh(), editor_->dataHigh() + 500);
    editor_->setTf(target());
    QCOMPARE(editor_->rangeHigh(), std::max(editor_->dataHigh(), target().color.back().x));
}

void TfEditorTest::readoutFollowsTheCursor() {
    const QPoint on = editor_->opacityPos(1).toPoint();
    QTest::mouseMove(editor_, on);
    QVERIFY2(editor_->readout().startsWith("point 2: "), qPrintable(editor_->readout()));
    QVERIFY(editor_->readout().contains(QString::number(target().opacity[1].x, 'f', 1) + " HU"));
    const QRectF a = editor_->curveArea();
    QTest::mouseMove(editor_, QPoint(int(a.left() + 3), int(a.bottom() - 0.5 * a.height())));
    QVERIFY2(editor_->readout().contains("opacity 0.5"), qPrintable(editor_->readout()));
}

void TfEditorTest::endPointsAreWhole() {
    // A point at the top right corner (the highest value, opacity 1): its handle fits the widget.
    TransferFunction1D tf = target();
    tf.opacity.back().x = editor_->rangeHigh();
    tf.opacity.back().alpha = 1.0;
    editor_->setTf(tf);
    const QPointF p = editor_->opacityPos(tf.opacity.size() - 1);
    QVERIFY(QRectF(editor_->rect()).adjusted(7, 7, -7, -7).contains(p));
    // And the axis labels live outside the dark plot.
    QVERIFY(editor_->curveArea().left() >= 40);
    QVERIFY(editor_->colourArea().top() >= editor_->curveArea().bottom() + 16);
    editor_->setTf(target());
}

void TfEditorTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(TfEditorTest)
#include "tf_editor_test.moc"
