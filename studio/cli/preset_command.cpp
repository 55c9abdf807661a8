// `tfstudio-cli preset --list` and `tfstudio-cli preset NAME [--volume V] -o TF.json`: the
// built-in presets as ParaView presets (MR ones placed on the volume's percentiles).
#include <cstdio>

#include "cli_common.h"
#include "tfs/core/atomic_file.h"
#include "tfs/tf/presets.h"
#include "tfs/tf/tf_io.h"

namespace tfs::cli {
namespace {

struct PresetArgs {
    std::string name, volume, output;
    bool list = false;
    VolumeOptions volumeOptions;
};

void run(const PresetArgs& a) {
    if (a.list || a.name.empty()) {
        for (const auto& p : presetList())
            std::printf("%-15s %s%s\n", p.name.c_str(), p.description.c_str(),
                        p.ct ? "" : " (needs --volume)");
        return;
    }
    if (a.output.empty()) throw InputError("preset: -o TF.json is required");
    const bool ct = [&] {
        for (const auto& p : presetList())
            if (p.name == a.name) return p.ct;
        (void)makePreset(a.name, Volume{});  // throws, naming the presets
        return true;
    }();
    if (!ct && a.volume.empty())
        throw InputError("preset " + a.name +
                         " is scaled to a volume's percentiles: give --volume");
    checkWritable(a.output);
    const Volume volume = a.volume.empty() ? Volume{} : a.volumeOptions.load(a.volume);
    saveTransferFunction(a.output, makePreset(a.name, volume));
    std::printf("wrote %s\n", a.output.c_str());
}

}  // namespace

void addPresetCommand(CLI::App& app) {
    auto args = std::make_shared<PresetArgs>();
    CLI::App* sub = app.add_subcommand("preset", "List the built-in TF presets or write one");
    sub->add_option("name", args->name, "Preset name (ct-bone, mr-skin, ...)");
    sub->add_flag("--list", args->list, "List the presets");
    sub->add_option("--volume", args->volume, "Volume an MR preset is scaled to");
    sub->add_option("-o,--output", args->output, "Output TF (ParaView preset JSON)");
    args->volumeOptions.add(*sub);
    sub->callback([args] { run(*args); });
}

}  // namespace tfs::cli
