// Fuzzes the edit spec reader. Paths in a spec resolve against the seed corpus's folder, so the
// fuzzer reaches the checks behind a spec that names the real sample TFs and masks.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "tfs/core/error.h"
#include "tfs/edit/edit_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        (void)tfs::parseEditSpec(tfs::fuzz::text(data, size), TFS_FUZZ_BASE_DIR, "fuzz.json");
    } catch (const tfs::Error&) {
    }
    return 0;
}
