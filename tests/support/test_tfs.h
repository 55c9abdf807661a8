#pragma once
// Transfer functions the timeline and export tests share: a flat-coloured opacity band.
#include "tfs/tf/transfer_function.h"

namespace tfs::test {

/// Opaque (0.9) between lo + 50 and hi - 50, ramping to 0 at lo and hi, one colour.
inline TransferFunction1D band(double lo, double hi, Rgb rgb) {
    TransferFunction1D tf;
    tf.color = {{lo, rgb}, {hi, rgb}};
    tf.opacity = {{lo, 0.0}, {lo + 50, 0.9}, {hi - 50, 0.9}, {hi, 0.0}};
    return tf;
}

}  // namespace tfs::test
