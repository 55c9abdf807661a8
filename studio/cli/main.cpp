// tfstudio-cli: scripting access to the engine. Exit codes: 0 success, 2 bad input (one line on
// stderr naming the file and the problem), 1 an internal error.
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli_common.h"
#include "interrupt.h"
#include "tfs/core/error.h"

int main(int argc, char** argv) {
    // Edits allocate and free image-sized buffers thousands of times; keeping freed memory in the
    // process avoids a page fault storm (measured: up to 3x slower similarity at 512 px).
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    tfs::cli::installInterruptHandlers();
    CLI::App app{"tfstudio-cli: design transfer functions by editing rendered images"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "tfstudio 0.1.0");
    tfs::cli::addInfoCommand(app);
    tfs::cli::addRenderCommand(app);
    tfs::cli::addEditCommand(app);
    tfs::cli::addSimilarityCommand(app);
    tfs::cli::addTweenCommand(app);
    tfs::cli::addCompareCommand(app);
    tfs::cli::addExportCommand(app);
    tfs::cli::addFarmCommand(app);
    tfs::cli::addSelectCommand(app);
    tfs::cli::addViewpointCommand(app);
    tfs::cli::addMetricCheckCommand(app);
    tfs::cli::addPresetCommand(app);
    // CLI11 2.1 reports an unknown subcommand as "a subcommand is required": name it instead.
    if (argc > 1 && argv[1][0] != '-') {
        try {
            (void)app.get_subcommand(argv[1]);
        } catch (const CLI::OptionNotFound&) {
            std::cerr << "tfstudio-cli: unknown subcommand '" << argv[1]
                      << "' (expected info, render, edit, similarity, select, viewpoint, tween, "
                         "compare, export, farm, metric-check or preset; see "
                         "--help)\n";
            return 2;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "tfstudio-cli: " << e.what() << " (see --help)\n";
        return 2;
    } catch (const tfs::Cancelled&) {
        std::cerr << "tfstudio-cli: cancelled\n";
        return 130;
    } catch (const tfs::InputError& e) {
        std::cerr << "tfstudio-cli: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "tfstudio-cli: internal error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
