// `tfstudio-cli metric-check [SUITE.json] [--energy NAME]... [--json FILE] [--images DIR]`: runs
// the metric validity suite (tfs/edit/validity.h) under each energy and prints, per energy, the
// share of the suite's judgements it agrees with and every one it gets wrong.
#include <cstdio>
#include <filesystem>

#include "cli_common.h"
#include "tfs/core/atomic_file.h"
#include "tfs/edit/energy.h"
#include "tfs/edit/validity.h"

namespace tfs::cli {
namespace {

struct MetricCheckArgs {
    std::string suite = "samples/validity/suite.json";
    std::vector<std::string> energies;
    std::string json, images;
    int threads = 0;
};

void run(const MetricCheckArgs& a) {
    std::vector<std::string> energies = a.energies.empty() ? energyNames() : a.energies;
    for (const auto& e : energies) flagged("--energy", [&] { (void)parseEnergy(e); });
    if (!a.json.empty()) checkWritable(a.json);
    const ValiditySuite suite = loadValiditySuite(a.suite);
    ValidityOptions options;
    options.imageDir = a.images;
    options.threads = a.threads;
    const auto reports = runValiditySuite(suite, energies, options);
    std::printf("%s", validitySummary(reports).c_str());
    if (!a.json.empty()) writeFileAtomic(a.json, validityJson(reports));
}

}  // namespace

void addMetricCheckCommand(CLI::App& app) {
    auto a = std::make_shared<MetricCheckArgs>();
    CLI::App* sub = app.add_subcommand(
        "metric-check", "Check energies against the metric validity suite (user judgements)");
    sub->add_option("suite", a->suite, "Suite (JSON; default samples/validity/suite.json)");
    sub->add_option(
        "--energy", a->energies,
        "Energy to check (repeatable; default: every metric alone and " + defaultEnergy() + ")");
    sub->add_option("--json", a->json, "Also write every check as JSON here");
    sub->add_option("--images", a->images, "Write each case's candidates, labelled, here");
    addThreadsOption(*sub, a->threads, "Render threads");
    sub->callback([a] { run(*a); });
}

}  // namespace tfs::cli
