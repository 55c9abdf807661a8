#include "clipping_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>

#include "clip_geometry.h"
#include "studio_model.h"
#include "undo_commands.h"

namespace tfs::gui {
namespace {

QDoubleSpinBox* field(QWidget* parent, double range, int decimals) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(-range, range);
    box->setDecimals(decimals);
    // One undo step per value typed, not per digit.
    box->setKeyboardTracking(false);
    return box;
}

}  // namespace

ClippingPanel::ClippingPanel(StudioModel* model, QWidget* parent)
    : QDialog(parent),
      model_(model),
      boxOn_(new QCheckBox(tr("Crop box (mm)"), this)),
      cap_(new QCheckBox(tr("Cap the cuts (shade them as surfaces)"), this)),
      problem_(new QLabel(this)) {
    setWindowTitle(tr("Clipping"));
    auto* grid = new QGridLayout;
    grid->addWidget(boxOn_, 0, 0, 1, 4);
    const char* axes[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        grid->addWidget(new QLabel(tr("%1 from").arg(axes[a]), this), 1 + a, 0);
        for (int e = 0; e < 2; ++e) {
            bounds_[2 * a + e] = field(this, 1e6, 2);
            grid->addWidget(bounds_[2 * a + e], 1 + a, 1 + 2 * e);
        }
        grid->addWidget(new QLabel(tr("to"), this), 1 + a, 2);
    }
    auto* planes = new QGridLayout;
    const QString heads[] = {tr("nx"), tr("ny"), tr("nz"), tr("d (mm)")};
    for (int c = 0; c < 4; ++c) planes->addWidget(new QLabel(heads[c], this), 0, 1 + c);
    for (int i = 0; i < kMaxClipPlanes; ++i) {
        planeOn_[i] = new QCheckBox(tr("Plane %1").arg(i + 1), this);
        planes->addWidget(planeOn_[i], 1 + i, 0);
        for (int c = 0; c < 4; ++c) {
            plane_[i][c] = c < 3 ? field(this, 1, 3) : field(this, 1e6, 2);
            if (c < 3) plane_[i][c]->setSingleStep(0.1);
            planes->addWidget(plane_[i][c], 1 + i, 1 + c);
        }
    }
    problem_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(grid);
    layout->addWidget(new QLabel(tr("<b>Planes</b>: keep n . x >= d"), this));
    layout->addLayout(planes);
    layout->addWidget(cap_);
    layout->addWidget(problem_);

    connect(boxOn_, &QCheckBox::toggled, this, [this](bool on) {
        for (QDoubleSpinBox* b : bounds_) b->setEnabled(on);
        if (on && !showing_) seedBox();
        apply();
    });
    for (QDoubleSpinBox* b : bounds_)
        connect(b, &QDoubleSpinBox::valueChanged, this, [this] { apply(); });
    for (int i = 0; i < kMaxClipPlanes; ++i) {
        connect(planeOn_[i], &QCheckBox::toggled, this, [this, i](bool on) {
            for (QDoubleSpinBox* b : plane_[i]) b->setEnabled(on);
            if (on && !showing_) seedPlane(i);
            apply();
        });
        for (QDoubleSpinBox* b : plane_[i])
            connect(b, &QDoubleSpinBox::valueChanged, this, [this] { apply(); });
    }
    connect(cap_, &QCheckBox::toggled, this, [this] { apply(); });
    connect(model_, &StudioModel::clippingChanged, this, &ClippingPanel::showClipping);
    connect(model_, &StudioModel::volumeChanged, this, &ClippingPanel::showClipping);
    for (QDoubleSpinBox* b : bounds_) b->setEnabled(false);
    for (auto& row : plane_)
        for (QDoubleSpinBox* b : row) b->setEnabled(false);
    showClipping();
}

void ClippingPanel::seedBox() {
    if (!model_->volume()) return;
    const Volume& v = model_->volume()->volume();
    const auto e = v.extent();
    showing_ = true;
    for (int a = 0; a < 3; ++a) {
        bounds_[2 * a]->setValue(v.origin[a]);
        bounds_[2 * a + 1]->setValue(v.origin[a] + e[a]);
    }
    showing_ = false;
}

void ClippingPanel::seedPlane(int i) {
    if (!model_->volume()) return;
    const Volume& v = model_->volume()->volume();
    showing_ = true;
    plane_[i][0]->setValue(0);
    plane_[i][1]->setValue(0);
    plane_[i][2]->setValue(1);
    plane_[i][3]->setValue(v.origin[2] + v.extent()[2] / 2);
    showing_ = false;
}

Clipping ClippingPanel::fromFields() const {
    std::optional<std::array<double, 6>> crop;
    if (boxOn_->isChecked()) {
        crop.emplace();
        for (int i = 0; i < 6; ++i) (*crop)[i] = bounds_[i]->value();
    }
    std::vector<std::array<double, 4>> planes;
    for (int i = 0; i < kMaxClipPlanes; ++i)
        if (planeOn_[i]->isChecked())
            planes.push_back({plane_[i][0]->value(), plane_[i][1]->value(), plane_[i][2]->value(),
                              plane_[i][3]->value()});
    return makeClipping(crop, planes, cap_->isChecked(), "clipping");
}

void ClippingPanel::apply() {
    if (showing_) return;
    Clipping after;
    try {
        after = fromFields();
        if (model_->volume()) validate(after, model_->volume()->volume(), "clipping");
    } catch (const std::exception& e) {
        problem_->setText(QString::fromStdString(e.what()));
        return;
    }
    problem_->clear();
    if (sameClipping(after, model_->clipping())) return;
    model_->undoStack()->push(
        new SetClippingCommand(model_, model_->clipping(), after, tr("Change clipping")));
}

void ClippingPanel::showClipping() {
    const Clipping& c = model_->clipping();
    showing_ = true;
    boxOn_->setChecked(c.box.has_value());
    if (c.box)
        for (int i = 0; i < 6; ++i) bounds_[i]->setValue(c.box->bounds[i]);
    for (int i = 0; i < kMaxClipPlanes; ++i) {
        const bool on = i < int(c.planes.size());
        planeOn_[i]->setChecked(on);
        if (!on) continue;
        for (int k = 0; k < 3; ++k) plane_[i][k]->setValue(c.planes[i].normal[k]);
        plane_[i][3]->setValue(c.planes[i].d);
    }
    cap_->setChecked(c.cap);
    problem_->clear();
    showing_ = false;
}

}  // namespace tfs::gui
