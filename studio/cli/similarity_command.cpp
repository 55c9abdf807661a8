// `tfstudio-cli similarity A.png B.png [--mask M.png] [--threshold 80] [--metric NAME] [--json]`
// prints S of A (the target) against B (the source).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "tfs/core/error.h"
#include "tfs/similarity/metric.h"

namespace tfs::cli {
namespace {

struct SimilarityArgs {
    std::string target, source, mask, metric = "edge";
    double threshold = 80.0;
    bool json = false;
};

void run(const SimilarityArgs& a) {
    MetricOptions options;
    options.threshold = a.threshold;
    flagged("--threshold", [&] { validateOptions(options); });
    std::unique_ptr<SimilarityMetric> metric;
    flagged("--metric", [&] { metric = makeMetric(a.metric, options); });
    const Image target = readPng(a.target);
    const Image source = readPng(a.source);
    std::optional<Mask> mask;
    if (!a.mask.empty()) {
        mask = readMaskPng(a.mask);
        if (mask->width != source.width || mask->height != source.height)
            throw InputError(a.mask, "mask is " + std::to_string(mask->width) + "x" +
                                         std::to_string(mask->height) + ", the source is " +
                                         std::to_string(source.width) + "x" +
                                         std::to_string(source.height));
        if (mask->count() == 0) throw InputError(a.mask, "mask selects no pixels");
    }
    if (target.width != source.width || target.height != source.height)
        throw InputError(a.target, "is " + std::to_string(target.width) + "x" +
                                       std::to_string(target.height) + ", the source is " +
                                       std::to_string(source.width) + "x" +
                                       std::to_string(source.height));
    const auto prepared = metric->prepareSource(source, mask ? &*mask : nullptr);
    if (!prepared->scorable()) throw InputError(a.source, prepared->problem());
    const double s = metric->score(*prepared, *metric->prepareTarget(target));
    if (a.json) {
        nlohmann::json j{{"similarity", s},
                         {"metric", metric->name()},
                         {"source_edge_pixels", prepared->edgePixels()},
                         {"mask_pixels", prepared->maskPixels()}};
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        std::printf("%.6f\n", s);
    }
}

}  // namespace

void addSimilarityCommand(CLI::App& app) {
    auto args = std::make_shared<SimilarityArgs>();
    CLI::App* sub = app.add_subcommand("similarity", "Print S of a target image against a source");
    sub->add_option("target", args->target, "Target image (PNG)")->required();
    sub->add_option("source", args->source, "Source image (PNG)")->required();
    sub->add_option("--mask", args->mask, "Mask PNG on the source (white = selected)");
    sub->add_option("--threshold", args->threshold,
                    "contour-paper threshold on 8-bit (default 80)");
    sub->add_option("--metric", args->metric,
                    "edge (default), contour, contour-paper, ssim, hybrid");
    sub->add_flag("--json", args->json, "Machine-readable output");
    sub->callback([args] { run(*args); });
}

}  // namespace tfs::cli
