#pragma once
// The search and tween flags `tween`, `compare`, `export` and `farm` share, and the chunked
// tween (--segments) of `tween` and `compare`.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "run_setup.h"

namespace tfs::cli {

/// Registers --pace, --monotone-pacing, --seed, --generations, --population, --coherence,
/// --no-warm-start, --literal-targets, --no-cache and -q/--quiet on `sub`, filling `choices`.
void addTweenFlags(CLI::App& sub, RunChoices& choices);
/// Ctrl+C cancels the tween, and unless `quiet` its progress goes to stderr: a line updated in
/// place on a terminal, a line per solved in-between in a log.
void watchTween(timeline::TweenOptions& options, bool quiet);
/// Registers --method (linear, ot or similarity: overrides every segment's method) for `tween` and
/// `export`; `compare` runs them all.
void addMethodFlag(CLI::App& sub, RunChoices& choices);
/// The flags addTweenFlags and addMethodFlag fill, as command-line arguments (only those given;
/// --no-cache never: a farm needs its cache).
std::vector<std::string> tweenFlagArgs(const RunChoices& choices);

/// --segments A-B and --cache DIR of `tween` and `compare`.
struct SegmentChoices {
    std::string segments;
    void add(CLI::App& sub, RunChoices& choices);
};

/// `--segments A-B`: solves those segments into the tween cache (choices.cacheDir, else
/// OUTDIR/.cache) and writes nothing else; `method` overrides the segments' (compare: similarity,
/// the only method with something to solve). Prints one line per segment. Throws InputError for
/// a bad range or cache, and what the tween throws.
void solveSegments(const std::string& project, const RunChoices& choices, const std::string& range,
                   std::optional<timeline::TweenMethod> method);

}  // namespace tfs::cli
