#pragma once
// The JSON edit spec of `tfstudio-cli edit` (documented in docs/formats.md): which volume, the
// common camera, the operations with their source TFs, votes/alphas and masks, and the search
// settings. Relative paths resolve against the spec's folder.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/views.h"
#include "tfs/edit/edit.h"

namespace tfs {

struct EditSpec {
    std::filesystem::path volume;
    EditRequest request;  ///< with every TF and mask loaded
    std::string tfKind;   ///< "1d" or "2d"
    /// Cameras given as a named view (`"camera": {"view": "anterior", "zoom": 1.2}`): their
    /// angles come from the volume's patient frame, set by resolveNamedViews.
    std::optional<NamedView> view;  ///< of request.camera
    struct SourceView {
        std::size_t operation = 0, source = 0;  ///< request.operations[operation].sources[source]
        NamedView view{};
    };
    std::vector<SourceView> sourceViews;

    [[nodiscard]] bool hasNamedViews() const { return view || !sourceViews.empty(); }
};

/// Sets the angles of every camera of `spec` given as a named view from `volume`'s patient frame
/// (zoom and projection as written). Returns the fallback notice when a view was resolved on a
/// volume without a frame (empty otherwise). Does not throw.
std::string resolveNamedViews(EditSpec& spec, const Volume& volume);

/// Reads and checks a spec. Throws InputError naming the spec (and the field) for invalid JSON,
/// unknown ops or keys, unknown view names, missing files, out-of-range votes or alphas, masks that
/// cannot be read, TFs of the wrong kind. Masks drawn at another size are scaled to the edit size.
/// `size`, when given, replaces the spec's optimisation size before masks are scaled to it.
EditSpec loadEditSpec(const std::filesystem::path& path, std::optional<int> size = {});

/// Parses spec text; `baseDir` resolves relative paths and `what` names the spec in messages.
EditSpec parseEditSpec(const std::string& json, const std::filesystem::path& baseDir,
                       const std::string& what, std::optional<int> size = {});

}  // namespace tfs
