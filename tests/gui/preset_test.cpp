// The TF tab's preset list (issue 13): a thumbnail of every built-in preset on the open volume,
// and choosing one makes it the target as one undo step.
#include <QComboBox>
#include <QtTest>

#include "gui_test_support.h"
#include "preset_chooser.h"
#include "tf_panel.h"
#include "tfs/tf/presets.h"
#include "tfs/tf/tf_io.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

class PresetTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void everyPresetHasAThumbnailOfTheVolume();
    void choosingAPresetIsOneUndoStep();
    void cleanupTestCase();

  private:
    std::unique_ptr<MainWindow> window_;
    PresetChooser* chooser_ = nullptr;
};

void PresetTest::initTestCase() {
    isolate("tfstudio-preset-tests");
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    window_->tabs()->setCurrentWidget(window_->tfPanel());
    chooser_ = window_->tfPanel()->findChild<PresetChooser*>("preset-chooser");
    QVERIFY(chooser_);
    QVERIFY(waitUntil([&] { return chooser_->thumbnailsReady(); }, 60000));
}

void PresetTest::everyPresetHasAThumbnailOfTheVolume() {
    QCOMPARE(chooser_->count(), int(presetList().size()) + 1);  // and the "Presets..." title
    QImage bone, lung;
    for (int i = 1; i < chooser_->count(); ++i) {
        const QImage icon = chooser_->itemIcon(i).pixmap(48, 48).toImage();
        QVERIFY2(!icon.isNull(), qPrintable(chooser_->itemText(i)));
        if (chooser_->itemData(i).toString() == "ct-bone") bone = icon;
        if (chooser_->itemData(i).toString() == "ct-lung") lung = icon;
    }
    // Rendered from the volume with each preset: different presets, different pictures.
    QVERIFY(!bone.isNull() && !lung.isNull());
    QVERIFY(bone != lung);
}

void PresetTest::choosingAPresetIsOneUndoStep() {
    StudioModel* model = window_->model();
    const auto before = model->targetTf();
    const int steps = model->undoStack()->count();
    QVERIFY(chooser_->choose("ct-skin"));
    const TransferFunction expected = makePreset("ct-skin", model->volume()->volume());
    QCOMPARE(serializeTransferFunction(*model->targetTf()), serializeTransferFunction(expected));
    QCOMPARE(model->undoStack()->count(), steps + 1);
    QCOMPARE(model->undoStack()->undoText(), QString("preset ct-skin"));
    model->undoStack()->undo();
    QCOMPARE(model->targetTf().has_value(), before.has_value());
    if (before)
        QCOMPARE(serializeTransferFunction(*model->targetTf()), serializeTransferFunction(*before));
    QVERIFY(!chooser_->choose("no-such-preset"));
}

void PresetTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(PresetTest)
#include "preset_test.moc"
