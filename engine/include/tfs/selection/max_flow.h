#pragma once
// A small max-flow / min-cut solver (Dinic's algorithm) for the lazy-snapping region graph:
// a few thousand nodes, so simplicity beats Boykov-Kolmogorov's speed on pixel grids.
#include <vector>

namespace tfs {

class MaxFlow {
  public:
    explicit MaxFlow(int nodes);
    /// Terminal links: the cost of cutting i from the source (i ends up on the sink side) and
    /// from the sink (i ends up on the source side).
    void addTerminals(int i, double source, double sink);
    /// An undirected link of the given capacity.
    void addEdge(int a, int b, double capacity);
    /// Solves; returns the flow: the minimum cut's cost less, per node, the smaller of its two
    /// terminal costs (which every cut pays).
    double solve();
    /// After solve(): whether node i lies on the source side of the minimum cut.
    [[nodiscard]] bool sourceSide(int i) const { return level_[i] >= 0; }

  private:
    struct Arc {
        int to;
        double capacity;
    };
    void addArc(int a, int b, double forward, double backward);
    bool buildLevels();
    double push(int node, double limit);

    int source_, sink_;
    std::vector<Arc> arcs_;  // arc 2k and 2k + 1 are each other's reverse
    std::vector<std::vector<int>> out_;
    std::vector<int> level_, next_;
};

}  // namespace tfs
