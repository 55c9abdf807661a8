#pragma once
// The grey log-count image drawn under the 2D TF editor's widgets, from the engine's value x
// gradient-magnitude histogram (tfs/render/histogram.h).
#include <QImage>

#include "tfs/render/histogram.h"

namespace tfs::gui {

/// Grey image of log(1 + count), one pixel per bin, highest gradient in the top row.
QImage histogramImage(const ValueGradientHistogram& histogram);

}  // namespace tfs::gui
