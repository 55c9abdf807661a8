// The lazy-snapping graph cut's solver against brute force: on random
// small graphs its cut must cost exactly the cheapest of all 2^n labellings.
#include "tfs/selection/max_flow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>

namespace tfs {
namespace {

TEST(MaxFlow, CutsAsCheaplyAsBruteForce) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 300; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 9);
        std::vector<double> source(n), sink(n);
        for (int i = 0; i < n; ++i) {
            source[i] = 3 * u(rng), sink[i] = 3 * u(rng);
            const double r = u(rng);
            if (r < 0.15)
                source[i] = 1e12;  // fixed to the source side
            else if (r < 0.3)
                sink[i] = 1e12;  // fixed to the sink side
        }
        std::vector<std::array<double, 3>> edges;
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
                if (u(rng) < 0.5) edges.push_back({double(a), double(b), 2 * u(rng)});
        MaxFlow graph(n);
        for (int i = 0; i < n; ++i) graph.addTerminals(i, source[i], sink[i]);
        for (const auto& e : edges) graph.addEdge(int(e[0]), int(e[1]), e[2]);
        const double flow = graph.solve();
        const auto cost = [&](auto onSource) {
            double c = 0;
            for (int i = 0; i < n; ++i) c += onSource(i) ? sink[i] : source[i];
            for (const auto& e : edges)
                if (onSource(int(e[0])) != onSource(int(e[1]))) c += e[2];
            return c;
        };
        double best = 1e300;
        for (int m = 0; m < (1 << n); ++m)
            best = std::min(best, cost([&](int i) { return (m >> i & 1) != 0; }));
        const double found = cost([&](int i) { return graph.sourceSide(i); });
        EXPECT_NEAR(found, best, 1e-9 * std::max(1.0, best)) << "trial " << trial;
        double common = 0;
        for (int i = 0; i < n; ++i) common += std::min(source[i], sink[i]);
        EXPECT_NEAR(flow + common, best, 1e-9 * std::max(1.0, best)) << "trial " << trial;
    }
}

}  // namespace
}  // namespace tfs
