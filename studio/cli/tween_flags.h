#pragma once
// The search and tween flags `tween` and `compare` share.
#include <CLI/CLI.hpp>

#include "tfs/timeline/export.h"

namespace tfs::cli {

/// Registers --pace, --monotone-pacing, --seed, --generations, --population, --coherence,
/// --no-warm-start, --literal-targets and --no-cache on `sub`, filling `choices`.
void addTweenFlags(CLI::App& sub, timeline::RunChoices& choices);
/// Registers --method (linear, ot or similarity: overrides every segment's method) for `tween` and
/// `export`; `compare` runs them all.
void addMethodFlag(CLI::App& sub, timeline::RunChoices& choices);

}  // namespace tfs::cli
