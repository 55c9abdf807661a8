#include "tfs/selection/max_flow.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace tfs {

namespace {
constexpr double kEpsilon = 1e-9;
}

MaxFlow::MaxFlow(int nodes)
    : source_(nodes), sink_(nodes + 1), out_(nodes + 2), level_(nodes + 2), next_(nodes + 2) {}

void MaxFlow::addArc(int a, int b, double forward, double backward) {
    out_[a].push_back(static_cast<int>(arcs_.size()));
    arcs_.push_back({b, forward});
    out_[b].push_back(static_cast<int>(arcs_.size()));
    arcs_.push_back({a, backward});
}

void MaxFlow::addTerminals(int i, double source, double sink) {
    // Only the difference matters to the cut; sending the common part straight through keeps
    // the graph small and the solver's work down.
    const double common = std::min(source, sink);
    if (source - common > kEpsilon) addArc(source_, i, source - common, 0.0);
    if (sink - common > kEpsilon) addArc(i, sink_, sink - common, 0.0);
}

void MaxFlow::addEdge(int a, int b, double capacity) {
    if (capacity > kEpsilon) addArc(a, b, capacity, capacity);
}

bool MaxFlow::buildLevels() {
    std::fill(level_.begin(), level_.end(), -1);
    std::queue<int> queue;
    level_[source_] = 0;
    queue.push(source_);
    while (!queue.empty()) {
        const int n = queue.front();
        queue.pop();
        for (int a : out_[n]) {
            const Arc& arc = arcs_[a];
            if (arc.capacity > kEpsilon && level_[arc.to] < 0) {
                level_[arc.to] = level_[n] + 1;
                queue.push(arc.to);
            }
        }
    }
    return level_[sink_] >= 0;
}

double MaxFlow::push(int node, double limit) {
    if (node == sink_) return limit;
    for (int& k = next_[node]; k < static_cast<int>(out_[node].size()); ++k) {
        const int a = out_[node][k];
        Arc& arc = arcs_[a];
        if (arc.capacity <= kEpsilon || level_[arc.to] != level_[node] + 1) continue;
        const double sent = push(arc.to, std::min(limit, arc.capacity));
        if (sent > kEpsilon) {
            arc.capacity -= sent;
            arcs_[a ^ 1].capacity += sent;
            return sent;
        }
    }
    return 0.0;
}

double MaxFlow::solve() {
    double flow = 0.0;
    while (buildLevels()) {
        std::fill(next_.begin(), next_.end(), 0);
        while (const double sent = push(source_, std::numeric_limits<double>::infinity()))
            flow += sent;
    }
    // buildLevels() left the levels of the last search: >= 0 exactly on the source side.
    return flow;
}

}  // namespace tfs
