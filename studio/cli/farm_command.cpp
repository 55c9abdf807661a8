// `tfstudio-cli farm PROJECT -o OUT --slurm [--chunks N] [--partition P] [--dry-run]`: an export
// cut into Slurm jobs on a shared file system (docs/farm.md): one job array for the similarity
// segments (`tween --segments`), one for frame chunks after it (`export --frames`,
// --dependency=afterok) and one assembly job (`export --assemble`). `farm status DIR` and
// `farm resubmit DIR [--chunk K]` follow it up. Slurm schedules; nothing here does.
#include <sys/vfs.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "cli_common.h"
#include "export_flags.h"
#include "farm_jobs.h"
#include "farm_plan.h"
#include "slurm.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/timeline/lod.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"
#include "tween_flags.h"

namespace tfs::cli {
namespace {

namespace fs = std::filesystem;

struct FarmArgs {
    std::string project, out, dir, cache, partition, time, farmDir;
    ExportFlags video;
    RunChoices choices;
    int chunks = 4, cpus = 0;
    bool slurm = false, dryRun = false;
    std::vector<int> resubmitChunks;
};

/// What the file system under `path` is, by statfs magic, for the shared-storage note.
std::string fileSystem(const fs::path& path, bool& shared) {
    struct statfs s {};
    shared = false;
    if (statfs(path.c_str(), &s) != 0) return "unknown";
    static const std::map<long, std::pair<const char*, bool>> known{
        {0x6969, {"nfs", true}},         {0x0BD00BD0, {"lustre", true}},
        {0x47504653, {"gpfs", true}},    {0x19830326, {"beegfs", true}},
        {0xFF534D42, {"cifs", true}},    {0xFE534D42, {"smb2", true}},
        {0x00C36400, {"cephfs", true}},  {0x65735546, {"fuse", true}},
        {0xEF53, {"ext4", false}},       {0x58465342, {"xfs", false}},
        {0x9123683E, {"btrfs", false}},  {0x01021994, {"tmpfs", false}},
        {0x794C7630, {"overlay", false}}};
    const auto it = known.find(static_cast<long>(s.f_type));
    if (it == known.end()) return "unknown";
    shared = it->second.second;
    return it->second.first;
}

/// The absolute path of this tfstudio-cli, for the job scripts.
fs::path selfPath() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw Error("cannot find this program's path (" + ec.message() + ")");
    return p;
}

/// The project's segments after its LOD merges, for counting frames: a merge's structure does
/// not depend on the fused TF, so the run's first keyframe stands in for it (no search here).
timeline::Animation structure(const fs::path& project) {
    timeline::Animation a = timeline::loadProject(project);
    timeline::validate(a, project.string());
    std::vector<timeline::LodMerge> merges = a.lod;
    std::sort(merges.begin(), merges.end(),
              [](const auto& x, const auto& y) { return x.merge[0] > y.merge[0]; });
    for (const timeline::LodMerge& m : merges)
        timeline::replaceRun(a, m.merge.front(), m.merge.back(), a.keyframes[m.merge.front()]);
    a.lod.clear();
    return a;
}

std::vector<int> allTasks(std::size_t n) {
    std::vector<int> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<int>(i);
    return t;
}

void runSubmit(FarmArgs& a) {
    // Everything is checked before anything is written or submitted.
    if (a.project.empty())
        throw InputError("farm", "a PROJECT is required (or farm status|resubmit DIR)");
    if (a.out.empty()) throw InputError("-o", "the output video is required");
    if (!a.slurm) throw InputError("farm", "choose the scheduler: --slurm (the only one so far)");
    if (a.chunks < 1 || a.chunks > 10000) throw InputError("--chunks", "must be in 1..10000");
    if (a.cpus < 0) throw InputError("--cpus-per-task", "must be >= 1 (0: the cluster's default)");
    if (!a.dryRun && !slurm::available("sbatch"))
        throw InputError("--slurm", "sbatch is not on PATH: run farm on a Slurm submit host");
    (void)a.video.encoder(a.out);
    (void)runOptions(a.choices, {});
    if (a.choices.noCache) throw InputError("--no-cache", "a farm works through its cache");
    FarmPlan plan;
    plan.project = fs::absolute(a.project).lexically_normal();
    plan.out = fs::absolute(a.out).lexically_normal();
    const fs::path folder = plan.out.parent_path();
    plan.cache = a.cache.empty() ? folder / ".tfs-cache" : fs::absolute(a.cache).lexically_normal();
    plan.dir = a.dir.empty() ? fs::path(plan.out.string() + ".farm")
                             : fs::absolute(a.dir).lexically_normal();
    plan.cli = selfPath();
    const timeline::Animation animation = structure(plan.project);
    plan.frames = timeline::sequenceLength(animation);
    if (a.chunks > plan.frames)
        throw InputError("--chunks", std::to_string(a.chunks) + " chunks for " +
                                         std::to_string(plan.frames) + " frames");
    std::error_code ec;
    if (!fs::exists(animation.volume, ec))
        throw InputError(plan.project.string(),
                         "volume " + animation.volume.string() + " is missing");
    checkWritable(a.video.encoder(a.out).codec == video::Codec::PngSequence ? folder / ".tfs-probe"
                                                                            : plan.out);
    prepareCacheFolder(plan.cache, "--cache");
    prepareCacheFolder(plan.dir, "--dir");
    plan.chunks = splitFrames(plan.frames, a.chunks);
    std::optional<timeline::TweenMethod> method;
    if (!a.choices.method.empty()) method = timeline::parseMethod(a.choices.method, "--method");
    for (std::size_t s = 0; s < animation.segments.size(); ++s)
        if (method.value_or(animation.segments[s].method) == timeline::TweenMethod::Similarity)
            plan.tweenSegments.push_back(static_cast<int>(s));
    plan.tweenArgs = tweenFlagArgs(a.choices);
    plan.exportArgs = a.video.args();
    if (!a.partition.empty()) plan.directives.push_back("--partition=" + a.partition);
    if (!a.time.empty()) plan.directives.push_back("--time=" + a.time);
    if (a.cpus > 0) plan.directives.push_back("--cpus-per-task=" + std::to_string(a.cpus));
    writeFarm(plan);

    std::string local;
    for (const fs::path& p : {plan.cache, plan.dir, folder}) {
        bool shared = false;
        const std::string type = fileSystem(p, shared);
        if (!shared) local += (local.empty() ? "" : ", ") + p.string() + " (" + type + ")";
    }
    if (!local.empty())
        std::fprintf(stderr,
                     "farm: note: on a cluster of several nodes the cache, the farm folder and the "
                     "output must be on a file system every node shares; not known to be shared: "
                     "%s\n",
                     local.c_str());
    std::printf("farm %s: %d frames in %zu chunks, similarity segments to solve: %zu\n",
                plan.dir.string().c_str(), plan.frames, plan.chunks.size(),
                plan.tweenSegments.size());
    if (a.dryRun) std::printf("dry run, would submit:\n");
    std::string tween;
    if (!plan.tweenSegments.empty()) {
        tween = submitPiece(plan, Piece::Tween, allTasks(plan.tweenSegments.size()), "", a.dryRun);
        if (!a.dryRun)
            std::printf("tween segments: job %s (array of %zu)\n", tween.c_str(),
                        plan.tweenSegments.size());
    }
    const std::string frames = submitPiece(plan, Piece::Frames, allTasks(plan.chunks.size()),
                                           tween.empty() ? "" : "afterok:" + tween, a.dryRun);
    if (!a.dryRun)
        std::printf("frame chunks: job %s (array of %zu%s)\n", frames.c_str(), plan.chunks.size(),
                    tween.empty() ? "" : (", after " + tween).c_str());
    const std::string assemble =
        submitPiece(plan, Piece::Assemble, {}, "afterok:" + frames, a.dryRun);
    if (!a.dryRun) std::printf("assembly: job %s (after %s)\n", assemble.c_str(), frames.c_str());
}

}  // namespace

void addFarmCommand(CLI::App& app) {
    auto a = std::make_shared<FarmArgs>();
    CLI::App* sub = app.add_subcommand(
        "farm", "Export a project on a Slurm cluster: tween and frame job arrays, an assembly job");
    sub->add_option("project", a->project, "Animation project (JSON)");
    sub->add_option("-o,--out", a->out, "Output video (on a file system all nodes share)");
    sub->add_flag("--slurm", a->slurm, "Submit to Slurm with sbatch (the scheduler used)");
    sub->add_option("--chunks", a->chunks, "Frame chunks, one array task each (default 4)");
    sub->add_option("--partition", a->partition, "Slurm partition of every job");
    sub->add_option("--time", a->time, "Slurm time limit of every job, e.g. 00:30:00");
    sub->add_option("--cpus-per-task", a->cpus, "CPUs Slurm gives every job");
    sub->add_option("--dir", a->dir, "Farm folder: scripts, logs, job ids (default OUT.farm)");
    sub->add_option("--cache", a->cache, "Frame and tween cache (default OUT's folder/.tfs-cache)");
    sub->add_flag("--dry-run", a->dryRun,
                  "Write the scripts, print the sbatch commands, submit nothing");
    a->video.add(*sub);
    addMethodFlag(*sub, a->choices);
    addTweenFlags(*sub, a->choices);

    CLI::App* status = sub->add_subcommand("status", "Where each piece of a farm run stands");
    status->add_option("dir", a->farmDir, "Farm folder")->required();
    status->callback([a] { farmStatus(a->farmDir); });
    CLI::App* resubmit = sub->add_subcommand(
        "resubmit", "Resubmit the failed pieces of a farm run (or --chunk K) and the assembly");
    resubmit->add_option("dir", a->farmDir, "Farm folder")->required();
    resubmit->add_option("--chunk", a->resubmitChunks, "Only these frame chunks");
    resubmit->add_flag("--dry-run", a->dryRun, "Print what would be cancelled and submitted");
    resubmit->callback([a] { farmResubmit(a->farmDir, a->resubmitChunks, a->dryRun); });
    sub->callback([a, status, resubmit] {
        if (status->parsed() || resubmit->parsed()) return;
        runSubmit(*a);
    });
}

}  // namespace tfs::cli
