#include "message_bar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

namespace tfs::gui {

MessageBar::MessageBar(QWidget* parent) : QFrame(parent), label_(new QLabel(this)) {
    setObjectName("messageBar");
    label_->setWordWrap(true);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* close = new QToolButton(this);
    close->setText(QStringLiteral("✕"));
    close->setAutoRaise(true);
    close->setToolTip(tr("Dismiss"));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 4, 4);
    layout->addWidget(label_, 1);
    layout->addWidget(close);
    connect(close, &QToolButton::clicked, this, &QWidget::hide);
    hide();
}

void MessageBar::show(const QString& text, Kind kind) {
    kind_ = kind;
    label_->setText(text);
    setStyleSheet(kind == Kind::Error
                      ? "#messageBar { background: #f8d7da; border: 1px solid #d9534f; }"
                        " QLabel { color: #721c24; }"
                      : "#messageBar { background: #d9edf7; border: 1px solid #5bc0de; }"
                        " QLabel { color: #0c5460; }");
    setVisible(true);
}

QString MessageBar::text() const { return isVisible() ? label_->text() : QString(); }

}  // namespace tfs::gui
