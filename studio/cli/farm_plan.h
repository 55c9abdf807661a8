#pragma once
// A farm run on disk: how a project's export is cut into Slurm jobs (tween segments, frame
// chunks, one assembly), the sbatch scripts that run each piece through tfstudio-cli, the job
// ids submitted so far (farm.json), and the markers the scripts leave when a piece succeeds.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace tfs::cli {

enum class Piece { Tween, Frames, Assemble };
const char* toString(Piece piece);

/// One sbatch submission: of which script, the array tasks it ran (none for the assembly).
struct Submission {
    Piece piece = Piece::Frames;
    std::string job;
    std::vector<int> tasks;
    std::string dependency;
};

struct FarmPlan {
    std::filesystem::path project, out, cache, dir, cli;
    std::vector<std::string> tweenArgs, exportArgs;  ///< passed to every job's tfstudio-cli
    std::vector<std::string> directives;             ///< "#SBATCH" options of every job
    int frames = 0;
    std::vector<std::pair<int, int>> chunks;  ///< frame ranges, inclusive
    std::vector<int> tweenSegments;           ///< similarity segments (one tween task each)
    std::vector<Submission> submissions;      ///< in order; later ones supersede earlier

    [[nodiscard]] std::filesystem::path script(Piece piece) const;
    /// The marker a piece's script writes when task `task` succeeded (the assembly: task 0).
    [[nodiscard]] std::filesystem::path marker(Piece piece, int task) const;
    [[nodiscard]] bool done(Piece piece, int task) const;
    /// The latest submission's job (or "ID_TASK" array task) that ran `task` of `piece`; empty
    /// when none did.
    [[nodiscard]] std::string latestJob(Piece piece, int task) const;
    /// Every job id submitted.
    [[nodiscard]] std::vector<std::string> jobs() const;
};

/// `frames` frames cut into `chunks` contiguous ranges of (nearly) equal length.
std::vector<std::pair<int, int>> splitFrames(int frames, int chunks);

/// Writes the three scripts and farm.json into plan.dir (created; logs/ and done/ in it, the
/// markers of an earlier run there removed).
/// Throws InputError when the folder cannot be written.
void writeFarm(const FarmPlan& plan);
/// Rewrites farm.json alone (after a submission).
void saveFarm(const FarmPlan& plan);
/// Reads DIR/farm.json. Throws InputError naming it when missing or malformed.
FarmPlan loadFarm(const std::filesystem::path& dir);

/// Bash single quoting.
std::string shellQuote(const std::string& text);

}  // namespace tfs::cli
