#pragma once
// Transparent huge pages for the big voxel buffers. Writing a clinical CT's half gigabyte of
// floats (or its gigabyte of gradients) into fresh memory faults once per 4 KiB page, a quarter
// of a million faults that cost more than the writing; in 2 MiB pages it is a few hundred.
#include <cstddef>
#include <vector>

namespace tfs {

/// The size of a transparent huge page on x86-64 and most ARM64 kernels.
inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;

/// Asks the kernel to back the whole 2 MiB pages inside [p, p + bytes) with transparent huge
/// pages, where it offers them on request (Linux's "madvise" mode). Advice only: no effect on
/// other systems, below 2 MiB, or when no huge page is free. Call before first writing.
void adviseHugePages(void* p, std::size_t bytes) noexcept;

/// `voxels` resized to n values, to be overwritten in full (previous values are dropped), in
/// huge pages where offered.
inline void resizeForWriting(std::vector<float>& voxels, std::size_t n) {
    voxels.clear();
    voxels.reserve(n);
    adviseHugePages(voxels.data(), n * sizeof(float));
    voxels.resize(n);
}

}  // namespace tfs
