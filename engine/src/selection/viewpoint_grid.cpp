#include <algorithm>
#include <cmath>

#include "tfs/core/parallel.h"
#include "viewpoint_internal.h"

namespace tfs::selection_detail {

namespace {

// Opacity 1 would make the extinction infinite; this caps one voxel's opacity at 0.999.
constexpr float kMaxAlpha = 0.999f;
// Optical depth beyond which a voxel counts as hidden (transmittance e^-12, about 6e-6).
constexpr double kHidden = 12.0;

float gradientMagnitude(const Volume& v, int i, int j, int k) {
    const auto diff = [&](int axis) {
        std::array<int, 3> lo{i, j, k}, hi{i, j, k};
        lo[axis] = std::max(0, lo[axis] - 1);
        hi[axis] = std::min(v.dims[axis] - 1, hi[axis] + 1);
        const int steps = hi[axis] - lo[axis];
        if (steps == 0) return 0.0;
        return (v.at(hi[0], hi[1], hi[2]) - v.at(lo[0], lo[1], lo[2])) / (steps * v.spacing[axis]);
    };
    const double gx = diff(0), gy = diff(1), gz = diff(2);
    return static_cast<float>(std::sqrt(gx * gx + gy * gy + gz * gz));
}

}  // namespace

OpacityGrid buildOpacityGrid(const PreparedVolume& volume, const Lut& lut, double unit,
                             int gridSize, int threads, const Clipping& clipping) {
    const Volume& v = volume.volume();
    const LutDomain& dom = lut.domain;
    const int longest = *std::max_element(v.dims.begin(), v.dims.end());
    const int block = std::max(1, (longest + gridSize - 1) / gridSize);
    OpacityGrid g;
    for (int q = 0; q < 3; ++q) {
        g.dims[q] = (v.dims[q] + block - 1) / block;
        g.spacing[q] = v.spacing[q] * block;
        // Blocks of full size: the last, partial one's centre is off by under half a block.
        g.origin[q] = v.origin[q] + (block - 1) / 2.0 * v.spacing[q];
    }
    const std::size_t n = std::size_t(g.dims[0]) * g.dims[1] * g.dims[2];
    g.extinction.assign(n, 0.0f);
    g.importance.assign(n, 0.0f);
    const bool twoD = dom.gradientBins > 1;
    const bool clipped = clipping.active();
    // One coarse slab per work item: slabs write disjoint coarse voxels.
    parallelFor(g.dims[2], threads, [&](int ck) {
        std::vector<double> ext(std::size_t(g.dims[0]) * g.dims[1], 0.0);
        std::vector<double> imp(ext.size(), 0.0), count(ext.size(), 0.0);
        for (int k = ck * block; k < std::min(v.dims[2], (ck + 1) * block); ++k)
            for (int j = 0; j < v.dims[1]; ++j)
                for (int i = 0; i < v.dims[0]; ++i) {
                    const std::size_t c = std::size_t(j / block) * g.dims[0] + i / block;
                    count[c] += 1.0;
                    // Clipped away: empty space, as the renderer sees it.
                    if (clipped && !keeps(clipping, {v.origin[0] + i * v.spacing[0],
                                                     v.origin[1] + j * v.spacing[1],
                                                     v.origin[2] + k * v.spacing[2]}))
                        continue;
                    const int vb = static_cast<int>(dom.valueToBin(v.at(i, j, k)) + 0.5f);
                    const int gb = twoD ? dom.gradientToBin(gradientMagnitude(v, i, j, k)) : 0;
                    const std::size_t cell = std::size_t(gb) * dom.valueBins + vb;
                    const float alpha = std::min(lut.rgba[cell][3], kMaxAlpha);
                    if (alpha <= 0.0f) continue;
                    ext[c] += -std::log(1.0 - alpha) / unit;
                    imp[c] += alpha;
                }
        for (std::size_t c = 0; c < ext.size(); ++c) {
            if (count[c] == 0) continue;
            const std::size_t out = std::size_t(ck) * ext.size() + c;
            g.extinction[out] = static_cast<float>(ext[c] / count[c]);
            g.importance[out] = static_cast<float>(imp[c] / count[c]);
        }
    });
    return g;
}

std::vector<float> transmittance(const OpacityGrid& grid, const std::array<double, 3>& direction) {
    // A ray from each important voxel towards the camera, one step per smallest coarse spacing,
    // trilinear extinction (0 outside the grid), stopped once the voxel is hidden for good.
    const std::array<int, 3>& d = grid.dims;
    const double h = std::min({grid.spacing[0], grid.spacing[1], grid.spacing[2]});
    std::array<double, 3> step;  // grid units per step, against the viewing direction
    for (int q = 0; q < 3; ++q) step[q] = -direction[q] * h / grid.spacing[q];
    const auto sigma = [&](double x, double y, double z) {
        const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y)),
                  z0 = static_cast<int>(std::floor(z));
        const double fx = x - x0, fy = y - y0, fz = z - z0;
        double s = 0.0;
        for (int c = 0; c < 8; ++c) {
            const int i = x0 + (c & 1), j = y0 + ((c >> 1) & 1), k = z0 + (c >> 2);
            if (i < 0 || j < 0 || k < 0 || i >= d[0] || j >= d[1] || k >= d[2]) continue;
            const double w =
                ((c & 1) ? fx : 1 - fx) * (((c >> 1) & 1) ? fy : 1 - fy) * ((c >> 2) ? fz : 1 - fz);
            s += w * grid.extinction[grid.index(i, j, k)];
        }
        return s;
    };
    std::vector<float> trans(grid.extinction.size(), 1.0f);
    for (int k = 0; k < d[2]; ++k)
        for (int j = 0; j < d[1]; ++j)
            for (int i = 0; i < d[0]; ++i) {
                const std::size_t v = grid.index(i, j, k);
                if (grid.importance[v] <= 0.0f) continue;
                double x = i, y = j, z = k, depth = 0.0;
                while (depth < kHidden) {
                    x += step[0], y += step[1], z += step[2];
                    if (x <= -1 || y <= -1 || z <= -1 || x >= d[0] || y >= d[1] || z >= d[2]) break;
                    depth += sigma(x, y, z) * h;
                }
                trans[v] = static_cast<float>(std::exp(-depth));
            }
    return trans;
}

double viewEntropy(const OpacityGrid& grid, const std::vector<float>& transmittance) {
    double total = 0.0, weighted = 0.0;
    std::size_t important = 0;
    for (std::size_t j = 0; j < grid.importance.size(); ++j) {
        if (grid.importance[j] <= 0.0f) continue;
        ++important;
        const double u = double(grid.importance[j]) * transmittance[j];
        if (u <= 0.0) continue;
        total += u;
        weighted += u * std::log(u);
    }
    if (important < 2) return 1.0;
    if (total <= 0.0) return 0.0;
    // H = -sum p log p with p = u / U, i.e. log U - sum(u log u) / U.
    return (std::log(total) - weighted / total) / std::log(double(important));
}

}  // namespace tfs::selection_detail
