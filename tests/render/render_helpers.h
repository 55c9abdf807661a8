#pragma once
// TFs and image measurements shared by the render tests.
#include <cmath>

#include "tfs/core/image.h"
#include "tfs/tf/transfer_function.h"

namespace tfs::test {

/// Opacity ramps 0 -> alpha over [lo, hi] and stays; one colour.
inline TransferFunction1D stepTf(double lo, double hi, double alpha, Rgb rgb) {
    TransferFunction1D tf;
    tf.color = {{lo, rgb}, {hi, rgb}};
    tf.opacity = {{lo, 0.0}, {hi, alpha}};
    return tf;
}

/// A band: opacity 0 outside [lo, hi], alpha on [lo+ramp, hi-ramp].
inline TransferFunction1D bandTf(double lo, double hi, double ramp, double alpha, Rgb rgb) {
    TransferFunction1D tf;
    tf.color = {{lo, rgb}, {hi, rgb}};
    tf.opacity = {{lo, 0.0}, {lo + ramp, alpha}, {hi - ramp, alpha}, {hi, 0.0}};
    return tf;
}

/// A 2D TF of one Kniss triangle widget: apex at `value` (width at the top, `height` up the
/// gradient axis), `baseWidth` at gradient 0.
inline TransferFunction2D triangleTf(double value, double width, double height, double baseWidth,
                                     double maxOpacity, Rgb rgb) {
    TriangleWidget w;
    w.value = value;
    w.width = width;
    w.height = height;
    w.baseWidth = baseWidth;
    w.rgb = rgb;
    w.maxOpacity = maxOpacity;
    TransferFunction2D tf;
    tf.widgets.push_back(w);
    return tf;
}

struct Blob {
    double area = 0;        ///< pixels differing from the background
    double cx = 0, cy = 0;  ///< centroid
    int minX = 1 << 30, maxX = -1, minY = 1 << 30, maxY = -1;
};

/// The pixels whose channel sum exceeds `threshold` above black.
inline Blob measure(const Image& image, int threshold = 30) {
    Blob b;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto* p = image.pixel(x, y);
            if (p[0] + p[1] + p[2] <= threshold) continue;
            b.area += 1;
            b.cx += x + 0.5;
            b.cy += y + 0.5;
            b.minX = std::min(b.minX, x);
            b.maxX = std::max(b.maxX, x);
            b.minY = std::min(b.minY, y);
            b.maxY = std::max(b.maxY, y);
        }
    if (b.area > 0) {
        b.cx /= b.area;
        b.cy /= b.area;
    }
    return b;
}

}  // namespace tfs::test
