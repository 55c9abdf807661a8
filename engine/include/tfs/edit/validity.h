#pragma once
// The metric validity suite (issue 11): labelled judgements a user would make about images,
// checked against an energy. A case is an edit (the edit-spec format, docs/formats.md) on a
// sample volume or a phantom with known layers, a set of candidates (TFs rendered from the edit's
// view, or images no TF made: noise, blank, shifted copies) and
//   rankings  "for this edit, candidate A must score a lower energy than candidate B", and
//   scores    "S of this image against term k's source lies below / above a bound".
// An energy is right only as far as it agrees with these; the suite's format and cases are in
// docs/metric-check.md. Grow it whenever a result looks wrong to a user.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tfs/core/image.h"
#include "tfs/edit/edit_spec.h"

namespace tfs {

struct ValidityCandidate {
    enum class Kind { Tf, Mix, Progress, Grain, Noise, Blank, Shift };
    Kind kind = Kind::Tf;
    std::string name;
    std::vector<TransferFunction> tfs;  ///< Tf: one; Mix: the TFs mixed
    std::vector<double> weights;        ///< Mix: per TF (opacity sum_k w_k alpha_k, clamped)
    /// Progress: the mix (1 - w) A + w B of two TFs whose image lies this far from A's towards
    /// B's on screen, dA / (dA + dB) with d the mean CIELAB delta E (found by bisection on w).
    double progress = 0;
    std::string of;          ///< Grain / Shift: the candidate changed
    double amplitude = 0;    ///< Grain: opacity multiplied by 1 + a u, u in [-1, 1]
    std::uint64_t seed = 1;  ///< Grain, Noise
    int dx = 0, dy = 0;      ///< Shift, in pixels
    [[nodiscard]] bool isImage() const {
        return kind == Kind::Noise || kind == Kind::Blank || kind == Kind::Shift;
    }
};

struct ValidityRanking {
    std::string better, worse;  ///< candidate names: E(better) < E(worse)
    std::string why;            ///< what a user sees, for the report
};

struct ValidityScore {
    std::string image;  ///< candidate name
    int term = -1;      ///< the edit's term, -1 = every term
    std::optional<double> min, max;
};

struct ValidityCase {
    std::string name;
    std::string kind;    ///< e.g. "fuse-occlusion", "blend", "delete", "score", "fuzzy"
    std::string about;   ///< one line: what a user expects
    std::string volume;  ///< a path, or "phantom:NAME:SIZE"
    EditRequest request;
    std::vector<ValidityCandidate> candidates;
    std::vector<ValidityRanking> rankings;
    std::vector<ValidityScore> scores;
};

struct ValiditySuite {
    std::filesystem::path path;
    std::vector<ValidityCase> cases;
};

/// Reads a suite. Relative paths resolve against its folder. Throws InputError naming the file
/// and the field: invalid JSON, unknown keys, missing TF files, a ranking or score naming an
/// unknown candidate, a grain or shift of an unknown or image candidate, a ranking of image
/// candidates (they have no TF, so no full energy).
ValiditySuite loadValiditySuite(const std::filesystem::path& path);

struct ValidityCheck {
    std::string caseName, kind, label;  ///< label e.g. "both < skin" or "S(noise, 1) <= 0.1"
    std::string why;
    bool passed = false;
    double left = 0, right = 0;  ///< energies of the two candidates, or the score and its bound
    std::string detail;          ///< rankings: each candidate's similarities and presences
};

struct ValidityReport {
    std::string energy;
    std::vector<ValidityCheck> checks;
    [[nodiscard]] int passed() const;
    [[nodiscard]] double share() const;  ///< passed / checks (0 when none)
    /// Checks of cases of one kind, and how many of them passed.
    [[nodiscard]] std::pair<int, int> kindPassed(const std::string& kind) const;
};

struct ValidityOptions {
    /// Candidate images (and a contact sheet per case) are written here when not empty.
    std::filesystem::path imageDir;
    int threads = 0;
};

/// Runs every case under each energy (names as parseEnergy takes). Volumes are loaded once.
/// Throws InputError for a volume that cannot be loaded or an unknown energy; a case whose
/// source the metric cannot score (e.g. contour on an edge-free source) fails its checks with the
/// reason rather than stopping the run.
std::vector<ValidityReport> runValiditySuite(const ValiditySuite& suite,
                                             const std::vector<std::string>& energies,
                                             const ValidityOptions& options = {});

/// The reports as text: per energy the share of checks passed, per kind, and every failing
/// check named with its numbers.
std::string validitySummary(const std::vector<ValidityReport>& reports);
/// As JSON (every check).
std::string validityJson(const std::vector<ValidityReport>& reports);

}  // namespace tfs
