// `tfstudio-cli edit SPEC.json -o OUTDIR [--seed N] [--size 256] [--compare-linear]`.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>

#include "cli_common.h"
#include "interrupt.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/edit/edit_report.h"
#include "tfs/edit/edit_spec.h"
#include "tfs/edit/energy.h"
#include "tfs/optimize/optimizer.h"
#include "tfs/similarity/metric.h"
#include "tfs/tf/tf_io.h"

namespace tfs::cli {
namespace {

struct EditArgs {
    std::string spec, outDir, metric, optimizer;
    std::optional<std::uint64_t> seed;
    std::optional<int> size, generations, population, threads;
    int finalSize = 512;
    bool compareLinear = false, quiet = false;
};

void prepareOutDir(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw InputError(dir.string(), "cannot create the output folder (" + ec.message() + ")");
}

void run(const EditArgs& a) {
    // Flag values first: a typo must not cost a volume load.
    if (!a.metric.empty()) flagged("--metric", [&] { (void)parseEnergy(a.metric); });
    if (!a.optimizer.empty()) flagged("--optimizer", [&] { (void)makeOptimizer(a.optimizer); });
    if (a.size && (*a.size < 16 || *a.size > 4096))
        throw InputError("--size must lie between 16 and 4096 pixels");
    if (a.finalSize < 16 || a.finalSize > 8192)
        throw InputError("--final-size must lie between 16 and 8192 pixels, got " +
                         std::to_string(a.finalSize));
    if (a.generations && (*a.generations < 0 || *a.generations > 100000))
        throw InputError("--generations must lie between 0 and 100000");
    if (a.population && (*a.population < 2 || *a.population > 10000))
        throw InputError("--population must lie between 2 and 10000");
    EditSpec spec = loadEditSpec(a.spec, a.size);
    EditRequest& req = spec.request;
    if (a.seed) req.optimizerSettings.seed = *a.seed;
    if (a.generations) req.optimizerSettings.maxGenerations = *a.generations;
    if (a.population) req.optimizerSettings.population = *a.population;
    if (a.threads) req.optimizerSettings.threads = *a.threads, req.render.threads = *a.threads;
    if (!a.metric.empty()) req.metric = a.metric;
    if (!a.optimizer.empty()) req.optimizer = a.optimizer;

    std::optional<Volume> read;
    flagged(a.spec + ": volume", [&] { read.emplace(loadVolume(spec.volume)); });
    printNotices(*read);
    if (const std::string n = resolveNamedViews(spec, *read); !n.empty()) printNotices({n});
    validate(req.render.clipping, *read, a.spec + ": clipping");
    const PreparedVolume volume(std::move(*read));  // one copy of the voxels, not two
    const std::filesystem::path out = a.outDir;
    prepareOutDir(out);
    // On a terminal the progress line updates in place; in a log, one line every 10 generations.
    const bool tty = isatty(fileno(stderr));
    const EditResult r = runEdit(volume, req, [&](const Progress& p) {
        if (interrupted()) return false;
        if (a.quiet) return true;
        if (tty)
            std::fprintf(stderr, "\rgeneration %3d  best energy %.4f  mean %.4f  evaluations %ld ",
                         p.generation, p.bestEnergy, p.meanEnergy, p.evaluations);
        else if (p.generation % 10 == 0)
            std::fprintf(stderr, "generation %3d  best energy %.4f  mean %.4f  evaluations %ld\n",
                         p.generation, p.bestEnergy, p.meanEnergy, p.evaluations);
        return true;
    });
    if (!a.quiet && tty) std::fprintf(stderr, "\n");

    saveTransferFunction(out / "target.tf.json", r.tf);
    RenderSettings finalSettings = req.render;
    finalSettings.width = finalSettings.height = a.finalSize;
    writePng(out / "target.png", render(volume, r.tf, req.camera, finalSettings));
    writePng(out / "target-edit-size.png", r.image);
    for (std::size_t i = 0; i < r.sourceImages.size(); ++i)
        if (r.terms[i].role != "keep")
            writePng(out / ("source" + std::to_string(i) + ".png"), r.sourceImages[i]);
    if (a.compareLinear) {
        saveTransferFunction(out / "linear.tf.json", r.linear.tf);
        writePng(out / "linear.png", render(volume, r.linear.tf, req.camera, finalSettings));
        std::vector<const Image*> row;
        for (std::size_t i = 0; i < r.sourceImages.size(); ++i)
            if (r.terms[i].role != "keep") row.push_back(&r.sourceImages[i]);
        row.push_back(&r.linear.image);
        row.push_back(&r.image);
        writePng(out / "comparison.png", sideBySide(row));
    }
    writeFileAtomic(out / "report.json", editReportJson(req, r));
    std::printf(
        "energy %.4f (best linear combination %.4f), %d generations, %ld evaluations, "
        "%.2f s, %s\n",
        r.energy, r.linear.energy, r.generations, r.evaluations, r.seconds, r.metric.c_str());
    for (const auto& t : r.terms) {
        std::printf("  %-7s %-24s %-6s target %.2f  S %.3f  (floor %.3f)",
                    toString(req.operations[t.operation].op), t.label.c_str(), t.role.c_str(),
                    t.target, t.similarity, t.floor);
        if (t.visibilityShare >= 0) std::printf("  on screen %.0f %%", 100 * t.visibilityShare);
        std::printf("\n");
    }
    for (const auto& note : r.notes) std::printf("  note: %s\n", note.c_str());
    std::printf("wrote %s\n", out.string().c_str());
}

}  // namespace

void addEditCommand(CLI::App& app) {
    auto args = std::make_shared<EditArgs>();
    CLI::App* sub = app.add_subcommand("edit", "Run a fuse/blend/delete edit and search its TF");
    sub->add_option("spec", args->spec, "Edit spec (JSON, see docs/formats.md)")->required();
    sub->add_option("-o,--output", args->outDir, "Output folder")->required();
    sub->add_option("--seed", args->seed, "Random seed (same seed, same result)");
    sub->add_option("--size", args->size, "Optimisation image size (square), overrides the spec");
    sub->add_option("--final-size", args->finalSize, "Size of target.png (default 512)");
    sub->add_option("--generations", args->generations, "Generation limit");
    sub->add_option("--population", args->population, "Population size");
    addThreadsOption(*sub, args->threads);
    sub->add_option("--metric", args->metric,
                    "Energy: a metric (edge, contour, contour-paper, ssim, hybrid), optionally "
                    "+visibility and +smooth; default " +
                        defaultEnergy());
    sub->add_option("--optimizer", args->optimizer, "ga (default) or cmaes");
    sub->add_flag("--compare-linear", args->compareLinear,
                  "Also write the best linear TF combination and a side-by-side comparison");
    sub->add_flag("-q,--quiet", args->quiet, "No progress lines");
    sub->callback([args] { run(*args); });
}

}  // namespace tfs::cli
