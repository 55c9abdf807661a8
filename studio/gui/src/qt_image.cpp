#include "qt_image.h"

#include <cstring>

namespace tfs::gui {

QImage toQImage(const Image& image) {
    if (image.empty()) return {};
    QImage out(image.width, image.height, QImage::Format_RGB888);
    for (int y = 0; y < image.height; ++y)
        std::memcpy(out.scanLine(y), image.pixel(0, y), static_cast<std::size_t>(image.width) * 3);
    return out;
}

QImage maskOverlay(const Mask& mask, QColor colour) {
    if (mask.empty()) return {};
    QImage out(mask.width, mask.height, QImage::Format_ARGB32);
    const QRgb on = qRgba(colour.red(), colour.green(), colour.blue(), colour.alpha());
    for (int y = 0; y < mask.height; ++y) {
        auto* row = reinterpret_cast<QRgb*>(out.scanLine(y));
        for (int x = 0; x < mask.width; ++x)
            row[x] = mask.values[static_cast<std::size_t>(y) * mask.width + x] ? on : 0u;
    }
    return out;
}

PixelRect toPixelRect(const QRect& rect) {
    const QRect r = rect.normalized();
    return {r.x(), r.y(), r.width(), r.height()};
}

QString describeTf(const TransferFunction& tf) {
    if (const auto* one = std::get_if<TransferFunction1D>(&tf))
        return QStringLiteral("%1 (1D, %2 opacity points)")
            .arg(QString::fromStdString(one->name))
            .arg(one->opacity.size());
    const auto& two = std::get<TransferFunction2D>(tf);
    return QStringLiteral("%1 (2D, %2 widgets)")
        .arg(QString::fromStdString(two.name))
        .arg(two.widgets.size());
}

}  // namespace tfs::gui
