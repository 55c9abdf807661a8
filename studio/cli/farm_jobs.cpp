#include "farm_jobs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "slurm.h"
#include "tfs/core/error.h"

namespace tfs::cli {

namespace fs = std::filesystem;

namespace {

void printCommand(const std::vector<std::string>& args, const fs::path& script) {
    std::string line = "sbatch --parsable";
    for (const std::string& a : args) line += " " + a;
    std::printf("  %s %s\n", line.c_str(), script.string().c_str());
}

}  // namespace

std::string submitPiece(FarmPlan& plan, Piece piece, const std::vector<int>& tasks,
                        const std::string& dependency, bool dryRun) {
    std::vector<std::string> args;
    if (!tasks.empty()) {
        std::string list;
        for (int t : tasks) {
            if (!list.empty()) list += ',';
            list += std::to_string(t);
        }
        args.push_back("--array=" + list);
    }
    if (!dependency.empty()) args.push_back("--dependency=" + dependency);
    if (dryRun) {
        printCommand(args, plan.script(piece));
        std::string placeholder = "<";  // built in steps: GCC 12 warns (-Wrestrict) on "<" + s
        placeholder += toString(piece);
        return placeholder + ">";
    }
    const std::string job = slurm::submit(args, plan.script(piece).string());
    plan.submissions.push_back({piece, job, tasks, dependency});
    saveFarm(plan);  // after each: a failure later still leaves the ids of what runs
    return job;
}

/// One line per piece: done (its marker), else its queue state, else what accounting says.
void farmStatus(const std::string& dir) {
    const FarmPlan plan = loadFarm(dir);
    const auto live = slurm::queued(plan.jobs());
    const auto past = slurm::accounted(plan.jobs());
    int pending = 0;
    auto line = [&](Piece piece, int task, const std::string& what) {
        const std::string job = plan.latestJob(piece, task);
        std::string state;
        if (plan.done(piece, task)) {
            state = "done";
        } else if (auto it = live.find(job); it != live.end()) {
            state = it->second.state;
            if (!it->second.reason.empty() && it->second.reason != "None")
                state += " (" + it->second.reason + ")";
        } else if (past && past->count(job)) {
            state = past->at(job).state + " (sacct)";
        } else {
            state = job.empty() ? "not submitted" : "not done and not queued";
        }
        pending += state != "done";
        std::printf("%-26s %-28s job %s\n", what.c_str(), state.c_str(),
                    job.empty() ? "-" : job.c_str());
    };
    std::printf("farm %s: %s -> %s, %d frames\n", plan.dir.string().c_str(),
                plan.project.string().c_str(), plan.out.string().c_str(), plan.frames);
    for (std::size_t i = 0; i < plan.tweenSegments.size(); ++i)
        line(Piece::Tween, static_cast<int>(i),
             "tween segment " + std::to_string(plan.tweenSegments[i]));
    for (std::size_t k = 0; k < plan.chunks.size(); ++k)
        line(Piece::Frames, static_cast<int>(k),
             "chunk " + std::to_string(k) + " (frames " + std::to_string(plan.chunks[k].first) +
                 "-" + std::to_string(plan.chunks[k].second) + ")");
    line(Piece::Assemble, 0, "assembly");
    if (!past)
        std::printf("(no Slurm accounting here: finished pieces are told by their markers)\n");
    std::printf("%s\n",
                pending == 0 ? "all done" : (std::to_string(pending) + " not done").c_str());
}

/// Resubmits what failed: a piece is redone when it has no marker and is not queued, or waits on
/// a dependency that can no longer be met. The cache keeps every frame that was finished.
void farmResubmit(const std::string& dir, const std::vector<int>& chunks, bool dryRun) {
    FarmPlan plan = loadFarm(dir);
    const auto live = slurm::queued(plan.jobs());
    auto stuck = [&](const std::string& job) {
        const auto it = live.find(job);
        return it != live.end() && it->second.reason == "DependencyNeverSatisfied";
    };
    auto redo = [&](Piece piece, int task) {
        const std::string job = plan.latestJob(piece, task);
        return !plan.done(piece, task) && (job.empty() || !live.count(job) || stuck(job));
    };
    std::vector<int> tweens, frames;
    std::vector<std::string> cancel;
    for (std::size_t i = 0; i < plan.tweenSegments.size() && chunks.empty(); ++i)
        if (redo(Piece::Tween, static_cast<int>(i))) tweens.push_back(static_cast<int>(i));
    for (int k : chunks) {
        if (k < 0 || k >= static_cast<int>(plan.chunks.size()))
            throw InputError("--chunk", std::to_string(k) + " is not a chunk of this farm (0-" +
                                            std::to_string(plan.chunks.size() - 1) + ")");
        const std::string job = plan.latestJob(Piece::Frames, k);
        if (live.count(job) && !stuck(job))
            throw InputError("--chunk", "chunk " + std::to_string(k) + " is queued as job " + job +
                                            " (" + live.at(job).state + "): scancel it first");
    }
    for (std::size_t k = 0; k < plan.chunks.size(); ++k) {
        const int task = static_cast<int>(k);
        const bool chosen = std::find(chunks.begin(), chunks.end(), task) != chunks.end();
        // A chunk waiting on a tween task that is redone must wait on the new one instead.
        if (chosen || (chunks.empty() && (redo(Piece::Frames, task) ||
                                          (!tweens.empty() && !plan.done(Piece::Frames, task)))))
            frames.push_back(task);
    }
    const std::string oldAssembly = plan.latestJob(Piece::Assemble, 0);
    // Redone pieces need a new assembly, even after a finished one (--chunk on a done farm).
    const bool assemble =
        !frames.empty() || !tweens.empty() ||
        (!plan.done(Piece::Assemble, 0) && (!live.count(oldAssembly) || stuck(oldAssembly)));
    if (tweens.empty() && frames.empty() && !assemble) {
        std::printf("nothing to resubmit: every piece is done or queued\n");
        return;
    }
    // Queued pieces that would be submitted again, and an assembly waiting on the old jobs, go.
    for (int k : frames)
        if (const std::string job = plan.latestJob(Piece::Frames, k); live.count(job))
            cancel.push_back(job);
    for (int i : tweens)
        if (const std::string job = plan.latestJob(Piece::Tween, i); live.count(job))
            cancel.push_back(job);
    if (assemble && live.count(oldAssembly)) cancel.push_back(oldAssembly);
    if (dryRun) {
        std::printf("dry run, would cancel:");
        for (const std::string& j : cancel) std::printf(" %s", j.c_str());
        std::printf("\nand submit:\n");
    } else {
        slurm::cancel(cancel);
        // Their markers go now, not when the new jobs start: status must not call them done.
        std::error_code ec;
        for (int k : frames) std::filesystem::remove(plan.marker(Piece::Frames, k), ec);
        for (int i : tweens) std::filesystem::remove(plan.marker(Piece::Tween, i), ec);
        if (assemble) std::filesystem::remove(plan.marker(Piece::Assemble, 0), ec);
    }
    // Old jobs still running are waited for (afterany): the assembly checks every frame itself.
    std::set<std::string> running;
    for (const auto& [id, state] : live)
        if (std::find(cancel.begin(), cancel.end(), id) == cancel.end() &&
            state.reason != "DependencyNeverSatisfied")
            running.insert(id.substr(0, id.find('_')));
    running.erase(oldAssembly);
    std::string tweenJob, framesJob;
    if (!tweens.empty()) {
        tweenJob = submitPiece(plan, Piece::Tween, tweens, "", dryRun);
        std::printf("tween tasks resubmitted: job %s\n", tweenJob.c_str());
    }
    if (!frames.empty()) {
        std::string after = tweenJob.empty() ? "" : "afterok:" + tweenJob;
        // Old tween tasks still running are waited for too: a chunk started before its segment
        // is solved would solve it again itself.
        std::string tweenRunning;
        for (const Submission& sub : plan.submissions)
            if (sub.piece == Piece::Tween && running.count(sub.job)) tweenRunning += ":" + sub.job;
        if (!tweenRunning.empty())
            after += (after.empty() ? "afterany" : ",afterany") + tweenRunning;
        framesJob = submitPiece(plan, Piece::Frames, frames, after, dryRun);
        std::string list;
        for (int k : frames) {
            if (!list.empty()) list += ',';
            list += std::to_string(k);
        }
        std::printf("chunks %s resubmitted: job %s\n", list.c_str(), framesJob.c_str());
    }
    if (assemble) {
        std::string dependency = framesJob.empty() ? "" : "afterok:" + framesJob;
        if (!running.empty()) {
            dependency += dependency.empty() ? "afterany" : ",afterany";
            for (const std::string& id : running) dependency += ":" + id;
        }
        const std::string job = submitPiece(plan, Piece::Assemble, {}, dependency, dryRun);
        std::printf("assembly: job %s%s\n", job.c_str(),
                    dependency.empty() ? "" : (" (" + dependency + ")").c_str());
    }
}

}  // namespace tfs::cli
