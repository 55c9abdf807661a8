#include "viewport_overlay.h"

#include <QCheckBox>
#include <QEvent>

#include "viewport_widget.h"

namespace tfs::gui {

ViewportOverlay::ViewportOverlay(ViewportWidget* viewport, StudioModel* model)
    : QWidget(viewport), viewport_(viewport), model_(model) {
    setAttribute(Qt::WA_NoSystemBackground);
    setGeometry(viewport->rect());
    viewport->installEventFilter(this);
    hide();
}

QCheckBox* ViewportOverlay::makeToggle(QWidget* parent, const QString& text,
                                       const QString& objectName, const QString& toolTip) {
    auto* box = new QCheckBox(text, parent);
    box->setObjectName(objectName);
    box->setToolTip(toolTip);
    connect(box, &QCheckBox::toggled, this, &QWidget::setVisible);
    return box;
}

bool ViewportOverlay::eventFilter(QObject* watched, QEvent* event) {
    if (watched == viewport_ && event->type() == QEvent::Resize) setGeometry(viewport_->rect());
    return QWidget::eventFilter(watched, event);
}

}  // namespace tfs::gui
