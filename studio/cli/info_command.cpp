// `tfstudio-cli info VOLUME [--json]`: what a volume holds, before choosing a TF for it.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.h"

namespace tfs::cli {
namespace {

struct InfoArgs {
    std::string volume;
    bool json = false;
    RawOptions raw;
};

void printText(const Volume& v, const VolumeInfo& info) {
    std::printf("%s\n", v.source.c_str());
    std::printf("  dims      %d x %d x %d (%zu voxels)\n", info.dims[0], info.dims[1], info.dims[2],
                v.voxelCount());
    std::printf("  spacing   %.4g x %.4g x %.4g mm\n", info.spacing[0], info.spacing[1],
                info.spacing[2]);
    std::printf("  origin    %.4g, %.4g, %.4g mm\n", info.origin[0], info.origin[1],
                info.origin[2]);
    std::printf("  type      %s\n", toString(info.sourceType));
    std::printf("  range     %.6g .. %.6g   mean %.6g   sd %.6g\n", info.minValue, info.maxValue,
                info.mean, info.stddev);
    std::printf("  percentiles  1%% %.6g   25%% %.6g   50%% %.6g   75%% %.6g   99%% %.6g\n",
                info.percentiles[0], info.percentiles[1], info.percentiles[2], info.percentiles[3],
                info.percentiles[4]);
    // A log-scaled bar per histogram bin: peaks of small materials (bone) stay visible.
    std::size_t peak = 1;
    for (auto c : info.histogram) peak = std::max(peak, c);
    const double logPeak = std::log1p(double(peak));
    std::printf("  histogram (log count)\n");
    const double width = (info.maxValue - info.minValue) / double(info.histogram.size());
    for (std::size_t b = 0; b < info.histogram.size(); ++b) {
        const int bar = static_cast<int>(40.0 * std::log1p(double(info.histogram[b])) / logPeak);
        std::printf("  %10.5g %s %zu\n", info.minValue + b * width, std::string(bar, '#').c_str(),
                    info.histogram[b]);
    }
}

void printJson(const Volume& v, const VolumeInfo& info) {
    nlohmann::json j;
    j["file"] = v.source;
    j["dims"] = info.dims;
    j["spacing"] = info.spacing;
    j["origin"] = info.origin;
    j["type"] = toString(info.sourceType);
    j["min"] = info.minValue;
    j["max"] = info.maxValue;
    j["mean"] = info.mean;
    j["stddev"] = info.stddev;
    j["percentiles"] = {{"1", info.percentiles[0]},
                        {"25", info.percentiles[1]},
                        {"50", info.percentiles[2]},
                        {"75", info.percentiles[3]},
                        {"99", info.percentiles[4]}};
    j["histogram"] = {{"min", info.minValue}, {"max", info.maxValue}, {"counts", info.histogram}};
    std::cout << j.dump(2) << "\n";
}

}  // namespace

void addInfoCommand(CLI::App& app) {
    auto args = std::make_shared<InfoArgs>();
    CLI::App* sub = app.add_subcommand("info",
                                       "Print a volume's dims, spacing, type, value range "
                                       "and histogram");
    sub->add_option("volume", args->volume, "Volume file or DICOM folder")->required();
    sub->add_flag("--json", args->json, "Machine-readable output");
    args->raw.add(*sub);
    sub->callback([args] {
        const Volume v = loadVolume(args->volume, args->raw.layout());
        const VolumeInfo info = describe(v, 32);
        if (args->json)
            printJson(v, info);
        else
            printText(v, info);
    });
}

}  // namespace tfs::cli
