// Fuzzes the project reader; what parses must serialize and parse back.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.h"
#include "tfs/core/error.h"
#include "tfs/timeline/project.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const auto project =
            tfs::timeline::parseProject(tfs::fuzz::text(data, size), TFS_FUZZ_BASE_DIR, "fuzz");
        const std::string again = tfs::timeline::serializeProject(project, TFS_FUZZ_BASE_DIR);
        try {
            (void)tfs::timeline::parseProject(again, TFS_FUZZ_BASE_DIR, "round trip");
        } catch (const tfs::Error&) {
            std::abort();  // what we wrote we must read
        }
    } catch (const tfs::Error&) {
    }
    return 0;
}
