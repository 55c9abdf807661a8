#include "farm_plan.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"

namespace tfs::cli {

using nlohmann::json;

const char* toString(Piece piece) {
    switch (piece) {
        case Piece::Tween:
            return "tween";
        case Piece::Frames:
            return "frames";
        case Piece::Assemble:
            return "assemble";
    }
    return "?";
}

namespace {

Piece parsePiece(const std::string& name, const std::string& file) {
    for (Piece p : {Piece::Tween, Piece::Frames, Piece::Assemble})
        if (name == toString(p)) return p;
    throw InputError(file, "unknown piece '" + name + "'");
}

std::string words(const std::vector<std::string>& args) {
    std::string s;
    for (const std::string& a : args) {
        s += ' ';
        s += shellQuote(a);
    }
    return s;
}

std::string bashArray(const std::vector<int>& values) {
    std::string s = "(";
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) s += ' ';
        s += std::to_string(values[i]);
    }
    return s + ")";
}

/// The script of one piece: the Slurm directives, then tfstudio-cli on this task's share, then
/// the marker (set -e: only after success). The marker goes first so a rerun starts unmarked.
std::string scriptText(const FarmPlan& p, Piece piece) {
    std::ostringstream s;
    const std::string name = toString(piece);
    s << "#!/bin/bash\n"
      << "# Written by tfstudio-cli farm: the " << name << " piece of " << p.project.string()
      << "\n# (docs/farm.md). Resubmit a failed task with: tfstudio-cli farm resubmit "
      << p.dir.string() << "\n"
      << "#SBATCH --job-name=tfs-" << name << "\n"
      << "#SBATCH --output=" << (p.dir / "logs").string() << "/" << name
      << (piece == Piece::Assemble ? "" : "-%a") << "-%j.out\n";
    for (const std::string& d : p.directives) s << "#SBATCH " << d << "\n";
    s << "set -euo pipefail\n";
    const std::string cli = shellQuote(p.cli.string()) + " ";
    const std::string common = " --cache " + shellQuote(p.cache.string());
    const std::string done = shellQuote((p.dir / "done").string() + "/" + name + "-");
    switch (piece) {
        case Piece::Tween:
            s << "segments=" << bashArray(p.tweenSegments) << "\n"
              << "task=$SLURM_ARRAY_TASK_ID\nsegment=${segments[task]}\n"
              << "rm -f " << done << "$task\n"
              << cli << "tween " << shellQuote(p.project.string()) << " -o "
              << shellQuote((p.dir / "tween").string()) << common
              << " --segments \"$segment-$segment\"" << words(p.tweenArgs) << "\n";
            break;
        case Piece::Frames: {
            std::vector<int> first, last;
            for (const auto& [a, b] : p.chunks) {
                first.push_back(a);
                last.push_back(b);
            }
            s << "first=" << bashArray(first) << "\nlast=" << bashArray(last) << "\n"
              << "task=$SLURM_ARRAY_TASK_ID\n"
              << "rm -f " << done << "$task\n"
              << cli << "export " << shellQuote(p.project.string()) << " -o "
              << shellQuote(p.out.string()) << common
              << " --frames \"${first[task]}-${last[task]}\" -q" << words(p.tweenArgs)
              << words(p.exportArgs) << "\n";
            break;
        }
        case Piece::Assemble:
            s << "task=0\nrm -f " << done << "$task\n"
              << cli << "export " << shellQuote(p.project.string()) << " -o "
              << shellQuote(p.out.string()) << common << " --assemble -q" << words(p.tweenArgs)
              << words(p.exportArgs) << "\n";
            break;
    }
    s << "touch " << done << "$task\n";
    return s.str();
}

json toJson(const FarmPlan& p) {
    json subs = json::array();
    for (const Submission& s : p.submissions)
        subs.push_back({{"piece", toString(s.piece)},
                        {"job", s.job},
                        {"tasks", s.tasks},
                        {"dependency", s.dependency}});
    return {{"project", p.project.string()},
            {"out", p.out.string()},
            {"cache", p.cache.string()},
            {"dir", p.dir.string()},
            {"cli", p.cli.string()},
            {"tween_args", p.tweenArgs},
            {"export_args", p.exportArgs},
            {"directives", p.directives},
            {"frames", p.frames},
            {"chunks", p.chunks},
            {"tween_segments", p.tweenSegments},
            {"submissions", subs}};
}

}  // namespace

std::string shellQuote(const std::string& text) {
    std::string q = "'";
    for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::filesystem::path FarmPlan::script(Piece piece) const {
    return dir / (std::string(toString(piece)) + ".sbatch");
}

std::filesystem::path FarmPlan::marker(Piece piece, int task) const {
    return dir / "done" / (std::string(toString(piece)) + "-" + std::to_string(task));
}

bool FarmPlan::done(Piece piece, int task) const {
    std::error_code ec;
    return std::filesystem::exists(marker(piece, task), ec);
}

std::string FarmPlan::latestJob(Piece piece, int task) const {
    for (auto it = submissions.rbegin(); it != submissions.rend(); ++it) {
        if (it->piece != piece) continue;
        if (piece == Piece::Assemble) return it->job;
        for (int t : it->tasks)
            if (t == task) return it->job + "_" + std::to_string(task);
    }
    return {};
}

std::vector<std::string> FarmPlan::jobs() const {
    std::vector<std::string> ids;
    for (const Submission& s : submissions) ids.push_back(s.job);
    return ids;
}

std::vector<std::pair<int, int>> splitFrames(int frames, int chunks) {
    std::vector<std::pair<int, int>> out;
    for (int k = 0; k < chunks; ++k) {
        const int a = static_cast<int>(static_cast<long>(frames) * k / chunks);
        const int b = static_cast<int>(static_cast<long>(frames) * (k + 1) / chunks) - 1;
        if (b >= a) out.emplace_back(a, b);
    }
    return out;
}

void writeFarm(const FarmPlan& plan) {
    std::error_code ec;
    // Markers of an earlier farm run into this folder would pass its pieces off as done.
    std::filesystem::remove_all(plan.dir / "done", ec);
    for (const char* sub : {"logs", "done", "tween"})
        std::filesystem::create_directories(plan.dir / sub, ec);
    if (ec)
        throw InputError(plan.dir.string(), "cannot create the farm folder (" + ec.message() + ")");
    for (Piece p : {Piece::Tween, Piece::Frames, Piece::Assemble})
        if (p != Piece::Tween || !plan.tweenSegments.empty())
            writeFileAtomic(plan.script(p), scriptText(plan, p));
    saveFarm(plan);
}

void saveFarm(const FarmPlan& plan) {
    writeFileAtomic(plan.dir / "farm.json", toJson(plan).dump(2) + "\n");
}

FarmPlan loadFarm(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / "farm.json";
    try {
        const json j = json::parse(readFile(file));
        FarmPlan p;
        p.project = j.at("project").get<std::string>();
        p.out = j.at("out").get<std::string>();
        p.cache = j.at("cache").get<std::string>();
        p.dir = j.at("dir").get<std::string>();
        p.cli = j.at("cli").get<std::string>();
        p.tweenArgs = j.at("tween_args").get<std::vector<std::string>>();
        p.exportArgs = j.at("export_args").get<std::vector<std::string>>();
        p.directives = j.at("directives").get<std::vector<std::string>>();
        p.frames = j.at("frames");
        p.chunks = j.at("chunks").get<std::vector<std::pair<int, int>>>();
        p.tweenSegments = j.at("tween_segments").get<std::vector<int>>();
        for (const json& s : j.at("submissions"))
            p.submissions.push_back({parsePiece(s.at("piece"), file.string()), s.at("job"),
                                     s.at("tasks").get<std::vector<int>>(), s.at("dependency")});
        return p;
    } catch (const json::exception& e) {
        throw InputError(file.string(), std::string("not a farm file: ") + e.what());
    }
}

}  // namespace tfs::cli
