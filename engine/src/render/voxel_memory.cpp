#include <cstdlib>
#include <new>

#include "render_internal.h"
#include "tfs/core/huge_pages.h"

namespace tfs::render_detail {
namespace {

constexpr std::size_t kHugePage = kHugePageBytes;
constexpr std::size_t kHugeFrom = std::size_t(32) << 20;

}  // namespace

void* allocateVoxels(std::size_t bytes) {
    if (bytes < kHugeFrom) return ::operator new(bytes);
    // Aligned to a huge page, so that all of it can be one.
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p == nullptr) throw std::bad_alloc();
    adviseHugePages(p, rounded);
    return p;
}

void freeVoxels(void* p, std::size_t bytes) noexcept {
    if (bytes < kHugeFrom)
        ::operator delete(p);
    else
        std::free(p);
}

}  // namespace tfs::render_detail
