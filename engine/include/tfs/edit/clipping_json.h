#pragma once
// The clipping object of edit specs and animation projects (docs/formats.md, "Clipping"):
//   {"crop": [x0, x1, y0, y1, z0, z1], "planes": [[nx, ny, nz, d], ...], "cap": false}
// every key optional, world mm, a plane keeping n . x >= d.
#include <string>

#include "tfs/render/clipping.h"

namespace tfs {

/// Parses the object's JSON text. Throws InputError "<what>: ..." for invalid JSON, unknown
/// keys, wrong types, and what makeClipping rejects (zero normal, NaN, inverted box, more than
/// kMaxClipPlanes planes). The volume is checked later (validate).
Clipping parseClipping(const std::string& json, const std::string& what);

/// The object as JSON text (compact); "{}" for no clipping.
std::string serializeClipping(const Clipping& clipping);

}  // namespace tfs
