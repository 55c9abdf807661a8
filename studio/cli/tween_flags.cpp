#include "tween_flags.h"

namespace tfs::cli {

void addTweenFlags(CLI::App& sub, timeline::RunChoices& c) {
    sub.add_option("--pace", c.pace,
                   "alpha (default) or even: re-time the in-betweens to equal image change");
    sub.add_flag("--monotone-pacing", c.monotonePacing,
                 "Even pacing keeps S to the keyframes monotone (less even)");
    sub.add_option("--seed", c.seed, "GA seed (default 1)");
    sub.add_option("--generations", c.generations, "GA generations per frame (default 100)");
    sub.add_option("--population", c.population, "GA population (default 50)");
    sub.add_option("--coherence", c.coherence,
                   "Pull towards the previous frame's TF (default 0: off)");
    sub.add_flag("--no-warm-start", c.noWarmStart, "Do not seed a frame with the previous TF");
    sub.add_flag("--literal-targets", c.literalTargets,
                 "Aim at S = alpha (the paper) instead of the reachable range");
    sub.add_flag("--no-cache", c.noCache, "Neither read nor write OUTDIR/.cache");
}

void addMethodFlag(CLI::App& sub, timeline::RunChoices& c) {
    sub.add_option("--method", c.method,
                   "linear, ot (optimal transport) or similarity: overrides every segment");
}

}  // namespace tfs::cli
