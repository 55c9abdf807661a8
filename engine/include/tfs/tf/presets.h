#pragma once
// Built-in transfer-function presets: CT presets in Hounsfield units (after 3D Slicer's CT-Bone,
// CT-Soft-Tissue, CT-Lung ...) and MR presets placed on the volume's own percentiles (MR values
// have no absolute scale). Written out as ParaView presets by `tfstudio-cli preset`.
#include <string>
#include <vector>

#include "tfs/core/volume.h"
#include "tfs/tf/transfer_function.h"

namespace tfs {

struct PresetInfo {
    std::string name;         ///< "ct-bone", ...
    std::string description;  ///< one line
    bool ct = true;           ///< in HU; false: scaled to the volume's 1st..99th percentiles
};

/// Every preset, CT first. Does not throw.
const std::vector<PresetInfo>& presetList();

/// The named preset for `volume` (MR presets are placed on its 1st and 99th percentile;
/// CT presets ignore the volume). Throws InputError listing the names for an unknown one.
TransferFunction1D makePreset(const std::string& name, const Volume& volume);

/// The preset a volume opened without a TF gets: "ct-bone" for CT (modality CT, or values
/// reaching below -500, i.e. air in HU), "mr-skin" otherwise. Does not throw.
std::string defaultPresetName(const Volume& volume);

}  // namespace tfs
