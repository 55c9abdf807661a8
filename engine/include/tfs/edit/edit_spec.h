#pragma once
// The JSON edit spec of `tfstudio-cli edit` (documented in docs/formats.md): which volume, the
// common camera, the operations with their source TFs, votes/alphas and masks, and the search
// settings. Relative paths resolve against the spec's folder.
#include <filesystem>
#include <optional>
#include <string>

#include "tfs/edit/edit.h"

namespace tfs {

struct EditSpec {
    std::filesystem::path volume;
    EditRequest request;  ///< with every TF and mask loaded
    std::string tfKind;   ///< "1d" or "2d"
};

/// Reads and checks a spec. Throws InputError naming the spec (and the field) for invalid JSON,
/// unknown ops or keys, missing files, out-of-range votes or alphas, masks that cannot be read,
/// TFs of the wrong kind. Masks drawn at another size are scaled to the edit size.
/// `size`, when given, replaces the spec's optimisation size before masks are scaled to it.
EditSpec loadEditSpec(const std::filesystem::path& path, std::optional<int> size = {});

/// Parses spec text; `baseDir` resolves relative paths and `what` names the spec in messages.
EditSpec parseEditSpec(const std::string& json, const std::filesystem::path& baseDir,
                       const std::string& what, std::optional<int> size = {});

}  // namespace tfs
