#include "test_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace tfs::test {

std::filesystem::path sourceDir() {
    if (const char* s = std::getenv("TFS_SOURCE_DIR")) return s;
    return TFS_DEFAULT_SOURCE_DIR;
}

std::filesystem::path scratchDir() {
    std::filesystem::path base = std::filesystem::temp_directory_path() / "tfs-tests";
    if (const char* b = std::getenv("TFS_BINARY_DIR"))
        base = std::filesystem::path(b) / "test-scratch";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "unnamed";
    for (char& c : name)
        if (c == '/') c = '_';
    std::filesystem::path dir = base / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace tfs::test
