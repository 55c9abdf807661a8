#include "caption_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPushButton>

namespace tfs::gui {

CaptionDialog::CaptionDialog(const QString& title, const timeline::CaptionKey& key, QWidget* parent)
    : QDialog(parent),
      text_(new QLineEdit(QString::fromStdString(key.text), this)),
      duration_(new QDoubleSpinBox(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
    setWindowTitle(title);
    text_->setPlaceholderText(tr("e.g. Skull"));
    text_->setMinimumWidth(280);
    // Any positive duration, as the project file takes it (a caption shorter than its two
    // 0.25 s fades never shows fully, but opening one must not change it).
    duration_->setRange(0.01, 600.0);
    duration_->setSingleStep(0.5);
    duration_->setDecimals(2);
    duration_->setSuffix(tr(" s"));
    duration_->setValue(key.duration);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Text"), text_);
    form->addRow(tr("Shown for"), duration_);
    form->addRow(buttons_);
    const auto enableOk = [this] {
        buttons_->button(QDialogButtonBox::Ok)->setEnabled(!text().isEmpty());
    };
    connect(text_, &QLineEdit::textChanged, this, enableOk);
    enableOk();
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString CaptionDialog::text() const { return text_->text().trimmed(); }

double CaptionDialog::duration() const { return duration_->value(); }

}  // namespace tfs::gui
