#pragma once
// How the renderer's PreparedVolume stores a voxel's gradient, here in core so that the readers
// can tell what a volume will need in memory before allocating it.

namespace tfs {

/// How a PreparedVolume stores each voxel's gradient.
enum class VoxelLayout {
    /// exact below kCompactFromVoxels voxels, compact from there on
    automatic,
    /// value and gradient as 4 floats (16 bytes), interleaved so that one trilinear fetch
    /// yields both: the reference, bit for bit what every fixed-seed result was made with
    exact,
    /// gradient as 3 16-bit codes and a pad (8 bytes) scaled per axis, the value read from the
    /// volume's floats: half the memory, the same values, gradients within 1/32767 of the
    /// largest possible one (shading and 2D classification change by far less than a grey level)
    compact,
};

/// From this many voxels (a 512 x 512 x 256 CT) the automatic layout is compact: 16 bytes a
/// voxel would put a 460-slice CT past 2 GB; the sample data and the tests stay exact.
inline constexpr double kCompactFromVoxels = 512.0 * 512.0 * 256.0;

/// The layout `requested` resolves to for a volume of `voxels` voxels.
constexpr VoxelLayout resolveLayout(VoxelLayout requested, double voxels) {
    if (requested != VoxelLayout::automatic) return requested;
    return voxels >= kCompactFromVoxels ? VoxelLayout::compact : VoxelLayout::exact;
}
/// Bytes of memory per voxel of a prepared volume: the volume's floats (4) and the layout's
/// gradients (compact 8, exact 16: the value again beside the gradient).
constexpr double preparedBytesPerVoxel(VoxelLayout layout) {
    return 4.0 + (layout == VoxelLayout::compact ? 8.0 : 16.0);
}

}  // namespace tfs
