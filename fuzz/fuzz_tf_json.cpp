// Fuzzes the TF reader (1D points and 2D widgets) and, for what parses, the writer: a TF that
// was read must serialize and read back.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_support.h"
#include "tfs/core/error.h"
#include "tfs/tf/tf_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const auto tf = tfs::parseTransferFunction(tfs::fuzz::text(data, size), "fuzz.tf.json");
        const std::string again = tfs::serializeTransferFunction(tf);
        try {
            (void)tfs::parseTransferFunction(again, "round trip");
        } catch (const tfs::Error&) {
            std::abort();  // what we wrote we must read
        }
    } catch (const tfs::Error&) {
    }
    return 0;
}
