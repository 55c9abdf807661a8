#include "run_setup.h"

#include "tfs/core/error.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/clipping.h"
#include "tfs/timeline/cache_key.h"
#include "tfs/timeline/lod.h"
#include "tfs/timeline/pacing.h"

namespace tfs::cli {

timeline::SequenceOptions runOptions(const RunChoices& c, const std::string& volumeKey) {
    timeline::SequenceOptions o;
    if (!c.method.empty()) o.method = timeline::parseMethod(c.method, "--method");
    o.pace = timeline::parsePace(c.pace, "--pace");
    o.monotonePacing = c.monotonePacing;
    if (!(c.coherence >= 0)) throw InputError("--coherence", "must be >= 0");
    if (c.seed) o.tween.optimizer.seed = *c.seed;
    if (c.generations) o.tween.optimizer.maxGenerations = *c.generations;
    if (c.population) o.tween.optimizer.population = *c.population;
    o.tween.coherenceWeight = c.coherence;
    o.tween.warmStart = !c.noWarmStart;
    o.tween.mapTargets = !c.literalTargets;
    if (!c.noCache)
        o.tween.cacheDir = c.cacheDir.empty() ? std::filesystem::path(c.outDir) / ".cache"
                                              : std::filesystem::path(c.cacheDir);
    o.tween.volumeKey = volumeKey;
    return o;
}

LoadedRun loadRun(const std::filesystem::path& project, const RunChoices& choices) {
    (void)runOptions(choices, {});  // flags first: a typo must not cost a volume load
    timeline::Animation animation = timeline::loadProject(project);
    Volume loaded = loadVolume(animation.volume);
    for (std::size_t k = 0; k < animation.tracks.clipping.size(); ++k)
        validate(animation.tracks.clipping[k].clipping, loaded,
                 project.string() + ": tracks.clipping[" + std::to_string(k) + "].clipping");
    std::vector<std::string> notices = loaded.notices;
    if (const std::string n = timeline::resolveNamedViews(animation, loaded); !n.empty())
        notices.push_back(n);
    const auto key = timeline::volumeKey(loaded);
    LoadedRun run{std::move(animation), PreparedVolume(std::move(loaded)), runOptions(choices, key),
                  std::move(notices)};
    timeline::applyLod(run.animation, run.volume, run.options.tween.optimizer,
                       run.options.tween.metric);
    return run;
}

}  // namespace tfs::cli
