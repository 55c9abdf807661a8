#pragma once
// Where tests find the source tree and a scratch folder of their own.
#include <filesystem>
#include <string>

namespace tfs::test {

/// The repository root (TFS_SOURCE_DIR, set by CTest; else the one this build was made from).
std::filesystem::path sourceDir();
/// A fresh, empty folder for this test (removed and re-created), under the build tree's
/// test-scratch folder, named after the running test.
std::filesystem::path scratchDir();

}  // namespace tfs::test
