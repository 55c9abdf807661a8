#pragma once
// What `tween`, `compare`, `export` and `farm` start from: the flags they share, checked, then
// the project with its LOD merges applied and its volume ready for rendering.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tfs/render/renderer.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::cli {

/// What the command line chooses for a tween or comparison run, before it becomes options.
struct RunChoices {
    std::string outDir, method, pace = "alpha";
    std::string cacheDir;  ///< the tween cache; empty = OUTDIR/.cache
    std::optional<std::uint64_t> seed;
    std::optional<int> generations, population;
    double coherence = 0.0;
    bool noWarmStart = false, literalTargets = false, noCache = false, monotonePacing = false;
    bool quiet = false;  ///< no progress on stderr
};

/// Options for a run: the cache in cacheDir, else OUTDIR/.cache, unless noCache. Throws InputError
/// naming the flag for an unknown method, a pace other than alpha or even, or a negative coherence.
timeline::SequenceOptions runOptions(const RunChoices& choices, const std::string& volumeKey);

struct LoadedRun {
    timeline::Animation animation;
    PreparedVolume volume;
    timeline::SequenceOptions options;
    std::vector<std::string> notices;  ///< one line each, from reading the volume and views
};

/// The flags are checked before the volume is read. Throws InputError (bad flags, project,
/// volume or TF files, a clipping key's crop box outside the volume).
LoadedRun loadRun(const std::filesystem::path& project, const RunChoices& choices);

}  // namespace tfs::cli
