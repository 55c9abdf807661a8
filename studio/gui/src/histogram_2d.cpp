#include "histogram_2d.h"

#include <algorithm>
#include <cmath>

namespace tfs::gui {

QImage histogramImage(const ValueGradientHistogram& h) {
    if (h.counts.empty()) return {};
    QImage image(h.valueBins, h.gradientBins, QImage::Format_RGB32);
    const double top = std::log1p(double(*std::max_element(h.counts.begin(), h.counts.end())));
    for (int gb = 0; gb < h.gradientBins; ++gb) {
        auto* row = reinterpret_cast<QRgb*>(image.scanLine(h.gradientBins - 1 - gb));
        for (int vb = 0; vb < h.valueBins; ++vb) {
            const std::size_t c = h.at(vb, gb);
            // The editor's plot background where empty, up to light grey at the densest bin.
            const int grey = c == 0 || top <= 0 ? 30 : 50 + int(150 * std::log1p(double(c)) / top);
            row[vb] = qRgb(grey, grey, grey + (c == 0 ? 6 : 0));
        }
    }
    return image;
}

}  // namespace tfs::gui
