#include "tfs/core/phantoms.h"

#include <algorithm>
#include <cmath>

#include "tfs/core/error.h"

namespace tfs::phantom {
namespace {

Volume blank(int n, std::array<double, 3> spacing) {
    Volume v;
    v.dims = {n, n, n};
    v.spacing = spacing;
    v.sourceType = ScalarType::Float32;
    v.data.assign(v.voxelCount(), 0.0f);
    v.source = "phantom";
    return v;
}

// Coverage of a voxel by a ball, approximated by a linear ramp over one voxel at the surface, so
// edges are band-limited (no staircase) and gradients are well defined.
float ramp(double distance, double radius) {
    return static_cast<float>(std::clamp(radius - distance + 0.5, 0.0, 1.0));
}

template <class F>
void fill(Volume& v, F f) {
    for (int k = 0; k < v.dims[2]; ++k)
        for (int j = 0; j < v.dims[1]; ++j)
            for (int i = 0; i < v.dims[0]; ++i) v.data[v.index(i, j, k)] = f(i, j, k);
}

double dist(int i, int j, int k, double cx, double cy, double cz) {
    return std::sqrt((i - cx) * (i - cx) + (j - cy) * (j - cy) + (k - cz) * (k - cz));
}

}  // namespace

Volume sphere(int n, double radius, float inside, float outside, std::array<double, 3> spacing) {
    Volume v = blank(n, spacing);
    const double c = (n - 1) / 2.0;
    fill(v, [&](int i, int j, int k) {
        float t = ramp(dist(i, j, k, c, c, c), radius);
        return outside + t * (inside - outside);
    });
    return v;
}

Volume shell(int n, double r0, double r1, float value, float outside) {
    Volume v = blank(n, {1.0, 1.0, 1.0});
    const double c = (n - 1) / 2.0;
    fill(v, [&](int i, int j, int k) {
        double d = dist(i, j, k, c, c, c);
        float t = ramp(d, r1) - ramp(d, r0);
        return outside + t * (value - outside);
    });
    return v;
}

Volume twoMaterial(int n, float a, float b) {
    Volume v = blank(n, {1.0, 1.0, 1.0});
    const double c = (n - 1) / 2.0, r = n / 5.0;
    fill(v, [&](int i, int j, int k) {
        return a * ramp(dist(i, j, k, n * 0.27, c, c), r) +
               b * ramp(dist(i, j, k, n * 0.73, c, c), r);
    });
    return v;
}

Volume nestedShellCore(int n, float skin, float bone) {
    Volume v = blank(n, {1.0, 1.0, 1.0});
    const double c = (n - 1) / 2.0;
    fill(v, [&](int i, int j, int k) {
        double d = dist(i, j, k, c, c, c);
        float s = ramp(d, 0.45 * n) - ramp(d, 0.40 * n);
        float b = ramp(d, 0.2 * n);
        return skin * s + bone * b;
    });
    return v;
}

Volume headLike(int n) {
    Volume v = blank(n, {1.0, 1.0, 1.0});
    const double c = (n - 1) / 2.0;
    const double outer = 0.44 * n, bump = 0.06 * n;
    // Bumps sit on the shell's outer surface on the side facing the default camera (+Z).
    const double bumps[3][2] = {{0.0, 0.15}, {-0.15, -0.1}, {0.15, -0.1}};
    fill(v, [&](int i, int j, int k) {
        const double d = dist(i, j, k, c, c, c);
        float skin = ramp(d, outer);
        for (const auto& b : bumps) {
            const double bx = b[0] * n, by = b[1] * n;
            const double dz = std::sqrt(outer * outer - bx * bx - by * by);
            skin = std::max(skin, ramp(dist(i, j, k, c + bx, c + by, c + dz), bump));
        }
        float core = ramp(d, 0.26 * n);
        for (const double side : {-0.1, 0.1})
            core *= 1.0f - ramp(dist(i, j, k, c + side * n, c + 0.05 * n, c + 0.24 * n), 0.07 * n);
        const bool slot = std::fabs(i - c) <= 0.03 * n && j >= c - 0.15 * n &&
                          j <= c - 0.05 * n && k >= c + 0.15 * n;
        if (slot) core = 0.0f;
        // Layers add up: 0 outside, 500 in the shell, 1000 filling it, 1500 in the core, so no
        // boundary ramp of the core passes through the shell's values.
        return 500.0f * (skin + ramp(d, 0.38 * n) + core);
    });
    return v;
}

Volume cloudAndSphere(int n) {
    Volume v = blank(n, {1.0, 1.0, 1.0});
    const double c = (n - 1) / 2.0, sigma = 0.12 * n;
    fill(v, [&](int i, int j, int k) {
        const double d = dist(i, j, k, 0.3 * n, c, c);
        const float cloud = static_cast<float>(800.0 * std::exp(-0.5 * d * d / (sigma * sigma)));
        const float solid = ramp(dist(i, j, k, 0.72 * n, c, c), 0.15 * n);
        return std::max(cloud, 1500.0f * solid);
    });
    return v;
}

Volume slabs(int n, float front, float back) {
    Volume v = blank(n, {1.0, 1.0, 1.0});
    fill(v, [&](int, int, int k) {
        if (k >= n / 4 && k < n / 2) return back;  // the camera sits at +Z: high k is in front
        if (k >= n / 2 && k < 3 * n / 4) return front;
        return 0.0f;
    });
    return v;
}

Volume sphereRows(int n) {
    Volume v = blank(n, {1.0, 1.0, 1.0});
    const double r = n / 10.0, c = (n - 1) / 2.0;
    const float a[4] = {400, 500, 600, 700}, b[4] = {1300, 1400, 1500, 1600};
    fill(v, [&](int i, int j, int k) {
        float value = 1000.0f;
        for (int s = 0; s < 4; ++s) {
            const double x = n * (0.2 + 0.2 * s);
            // +Y is up in the default view: material A in the upper row.
            value += (a[s] - 1000.0f) * ramp(dist(i, j, k, x, n * 0.68, c), r);
            value += (b[s] - 1000.0f) * ramp(dist(i, j, k, x, n * 0.32, c), r);
        }
        return value;
    });
    return v;
}

std::vector<std::string> phantomNames() {
    return {"shell-core", "head-like", "two-material", "cloud-sphere", "slabs", "sphere-rows"};
}

Volume makePhantom(const std::string& name, int n) {
    if (n < 16 || n > 256)
        throw InputError("phantom " + name + ": size " + std::to_string(n) +
                         " lies outside [16, 256]");
    Volume v;
    if (name == "shell-core")
        v = nestedShellCore(n);
    else if (name == "head-like")
        v = headLike(n);
    else if (name == "two-material")
        v = twoMaterial(n);
    else if (name == "cloud-sphere")
        v = cloudAndSphere(n);
    else if (name == "slabs")
        v = slabs(n);
    else if (name == "sphere-rows")
        v = sphereRows(n);
    else {
        std::string known;
        for (const auto& k : phantomNames()) known += (known.empty() ? "" : ", ") + k;
        throw InputError("unknown phantom '" + name + "' (known: " + known + ")");
    }
    v.source = "phantom:" + name;
    return v;
}

}  // namespace tfs::phantom
