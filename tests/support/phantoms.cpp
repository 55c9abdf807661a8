#include "phantoms.h"

#include <algorithm>
#include <cmath>

namespace tfs::test {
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

}  // namespace tfs::test
