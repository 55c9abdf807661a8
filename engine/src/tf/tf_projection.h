#pragma once
// A 2D TF's 1D stand-in, written beside the 2D widgets so that ParaView, which ignores the
// tfstudio extension, still shows something sensible.
#include "tfs/tf/transfer_function.h"

namespace tfs::detail {

/// Opacity: the maximum over gradient magnitude at each sampled value. Colour: the 2D colour
/// where that maximum is reached (carried over from the nearest opaque sample where none is).
TransferFunction1D projectTo1D(const TransferFunction2D& tf);

}  // namespace tfs::detail
