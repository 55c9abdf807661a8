#pragma once
// The Slurm client tools the farm drives (sbatch, squeue, sacct, scancel), run as child
// processes. Slurm is the scheduler: nothing here decides where or when a job runs.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tfs::cli::slurm {

struct ToolResult {
    int status = -1;  ///< exit code; -1 when it could not run or died from a signal
    std::string out, err;
};

/// Runs argv[0] (looked up on PATH) with the rest as its arguments, stdin from /dev/null.
ToolResult runTool(const std::vector<std::string>& argv);

/// Whether `tool` is on PATH.
bool available(const std::string& tool);

/// `sbatch --parsable ARGS SCRIPT`: the job id. Throws Error with sbatch's message.
std::string submit(const std::vector<std::string>& args, const std::string& script);

struct TaskState {
    std::string state;   ///< PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, ...
    std::string reason;  ///< squeue's reason (e.g. Dependency, DependencyNeverSatisfied)
};

/// Live jobs and array tasks ("ID" or "ID_TASK") among `jobs`, from `squeue -r`. Throws Error
/// when squeue fails (e.g. no controller).
std::map<std::string, TaskState> queued(const std::vector<std::string>& jobs);

/// Finished and live tasks from `sacct`, or nothing when the cluster keeps no accounting.
std::optional<std::map<std::string, TaskState>> accounted(const std::vector<std::string>& jobs);

/// `scancel IDS` (jobs or array tasks). Throws Error with scancel's message.
void cancel(const std::vector<std::string>& ids);

}  // namespace tfs::cli::slurm
