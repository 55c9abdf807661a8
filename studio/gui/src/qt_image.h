#pragma once
// Conversions between the engine's images and Qt's (the only place pixels cross the boundary).
#include <QImage>
#include <QRect>

#include "tfs/core/image.h"
#include "tfs/core/mask_ops.h"
#include "tfs/tf/transfer_function.h"

namespace tfs::gui {

/// A deep copy (QImage owns its pixels, so it may outlive the engine image and cross threads).
QImage toQImage(const Image& image);
/// The mask as translucent colour over transparent pixels, for drawing on top of an image.
QImage maskOverlay(const Mask& mask, QColor colour);
/// QRect in image pixels -> the engine's rectangle.
PixelRect toPixelRect(const QRect& rect);
/// A short human name of a TF ("1D, 5 points" / "2D, 3 widgets"), for tooltips and labels.
QString describeTf(const TransferFunction& tf);

}  // namespace tfs::gui
