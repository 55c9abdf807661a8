#include "tfs/core/atomic_file.h"

#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "tfs/core/error.h"

namespace tfs {
namespace {

// The folder `path` goes to, after checking it exists and `path` is not itself a folder.
std::filesystem::path outputFolder(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw InputError(path.string(),
                         "cannot write: '" + folder.string() +
                             (fs::exists(folder, ec) ? "' is not a folder" : "' does not exist"));
    if (fs::is_directory(path, ec))
        throw InputError(path.string(), "cannot write: a folder of that name exists");
    return folder;
}

}  // namespace

void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes) {
    namespace fs = std::filesystem;
    const fs::path folder = outputFolder(path);
    std::error_code ec;
    // A unique name in the same folder, so the final rename is atomic on one file system.
    std::random_device rd;
    std::string name = ".";  // built piecewise: GCC 12 warns (-Wrestrict) on the chained form
    name += path.filename().string();
    name += ".tmp";
    name += std::to_string(rd() % 1000000);
    const fs::path tmp = folder / name;
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path.string(), "cannot write: folder is not writable");
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.flush();
        if (!out) {
            out.close();
            std::error_code ignored;
            fs::remove(tmp, ignored);
            throw InputError(path.string(), "write failed (disk full?)");
        }
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw InputError(path.string(), "cannot replace the file: " + ec.message());
    }
}

void checkWritable(const std::filesystem::path& path) {
    namespace fs = std::filesystem;
    const fs::path folder = outputFolder(path);
    std::error_code ec;
    const fs::path probe = folder / ".tfs-write-check";
    {
        std::ofstream out(probe, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path.string(), "cannot write: folder is not writable");
    }
    fs::remove(probe, ec);
}

std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path.string(), "file not found");
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path.string(), "is a folder, expected a file");
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > maxBytes)
        throw InputError(path.string(), "is " + std::to_string(size >> 20) +
                                            " MiB; a file of this kind holds at most " +
                                            std::to_string(maxBytes >> 20) + " MiB");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string(), "cannot be read (permissions?)");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace tfs
