#pragma once
// Identities for the tween and frame caches: a result is reused only when everything it was
// made from hashes the same.
#include <string>

#include "tfs/core/volume.h"

namespace tfs::timeline {

/// FNV-1a 64 of the text, as 16 hex digits. Throws nothing but std::bad_alloc.
std::string contentHash(const std::string& text);

/// The volume's identity: a hash of its dims, spacing, origin and voxels (so a changed data file
/// behind an unchanged header is noticed). Throws nothing but std::bad_alloc.
std::string volumeKey(const Volume& volume);

}  // namespace tfs::timeline
