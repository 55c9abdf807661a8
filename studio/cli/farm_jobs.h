#pragma once
// Submitting a farm's pieces to Slurm and following them up: `farm status`, `farm resubmit`.
#include <string>
#include <vector>

#include "farm_plan.h"

namespace tfs::cli {

/// Submits `piece` for array `tasks` (none for the assembly) after `dependency` (sbatch syntax,
/// empty = none) and records it in farm.json; with dryRun prints the sbatch command instead and
/// returns a placeholder id. Throws Error with sbatch's message.
std::string submitPiece(FarmPlan& plan, Piece piece, const std::vector<int>& tasks,
                        const std::string& dependency, bool dryRun);

/// Prints one line per piece: done, its queue state, its accounting state, or not done and not
/// queued. Throws InputError for a folder without farm.json, Error when squeue fails.
void farmStatus(const std::string& dir);

/// Resubmits the failed pieces (or the chunks given) and a new assembly. Throws InputError for a
/// chunk that does not exist or is still queued, Error when a Slurm tool fails.
void farmResubmit(const std::string& dir, const std::vector<int>& chunks, bool dryRun);

}  // namespace tfs::cli
