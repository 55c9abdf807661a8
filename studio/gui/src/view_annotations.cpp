#include "view_annotations.h"

#include <QPainter>
#include <QPainterPath>

#include "studio_model.h"
#include "tfs/render/annotations.h"
#include "viewport_widget.h"

namespace tfs::gui {

ViewAnnotations::ViewAnnotations(ViewportWidget* viewport, StudioModel* model)
    : ViewportOverlay(viewport, model) {
    setAttribute(Qt::WA_TransparentForMouseEvents);  // the viewport still orbits and zooms
}

QCheckBox* ViewAnnotations::makeToggle(QWidget* parent) {
    return ViewportOverlay::makeToggle(
        parent, tr("Letters"), "view-annotations",
        tr("Patient direction letters at the edges and a scale bar in mm (orthographic "
           "views); volume axes (+X, ...) when the file has no patient frame"));
}

void ViewAnnotations::paintEvent(QPaintEvent*) {
    const auto volume = model_->volume();
    const QRect r = viewport_->imageRect();
    if (!volume || viewport_->image().isNull() || r.height() < 16) return;
    const Volume& v = volume->volume();
    const Camera camera = viewport_->camera();
    EdgeLabels labels;
    std::optional<ScaleBar> bar;
    try {
        labels = edgeLabels(v, camera);
        bar = scaleBar(v, camera, r.width(), r.height());
    } catch (const std::exception&) {
        return;  // a camera the renderer refuses too: the view shows its error
    }
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    QFont font = p.font();
    font.setPixelSize(annotationFontHeight(r.width(), r.height()));
    p.setFont(font);
    const QFontMetrics m(font);
    const int margin = std::max(3, font.pixelSize() / 3);
    // White over a dark outline, as the library draws it: legible on bone and on black.
    auto text = [&](QPoint at, const QString& s) {
        QPainterPath path;
        path.addText(at, font, s);
        p.strokePath(path, QPen(Qt::black, 2.5));
        p.fillPath(path, Qt::white);
    };
    const int middle = r.center().y() + (m.ascent() - m.descent()) / 2;
    const QString left = QString::fromStdString(labels.left),
                  right = QString::fromStdString(labels.right),
                  top = QString::fromStdString(labels.top),
                  bottom = QString::fromStdString(labels.bottom);
    text({r.left() + margin, middle}, left);
    text({r.right() - margin - m.horizontalAdvance(right), middle}, right);
    text({r.center().x() - m.horizontalAdvance(top) / 2, r.top() + margin + m.ascent()}, top);
    text({r.center().x() - m.horizontalAdvance(bottom) / 2, r.bottom() - margin - m.descent()},
         bottom);
    if (bar) {
        const int length = static_cast<int>(std::lround(bar->pixels));
        const int thick = std::max(2, font.pixelSize() / 6);
        const QRect line(r.right() - margin - length, r.bottom() - margin - thick, length, thick);
        p.fillRect(line.adjusted(-1, -1, 1, 1), Qt::black);
        p.fillRect(line, Qt::white);
        const QString label = QString("%1 mm").arg(bar->millimetres);
        text({line.center().x() - m.horizontalAdvance(label) / 2, line.top() - 3 - m.descent()},
             label);
    }
}

}  // namespace tfs::gui
