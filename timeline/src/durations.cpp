#include "tfs/timeline/durations.h"

#include <numeric>

#include "tfs/timeline/fisheye.h"

namespace tfs::timeline {

std::vector<double> frameDurations(const Animation& a, const Sequence& seq) {
    std::vector<double> base, positions;
    double focusPosition = 0;
    std::size_t key = 0;
    for (std::size_t j = 0; j < seq.frames.size(); ++j) {
        double d = 1.0 / a.fps;
        if (seq.frames[j].keyframe) {
            if (key < a.keyframes.size() && !seq.holdsExpanded) d += a.keyframes[key].hold;
            if (a.fisheye && static_cast<std::size_t>(a.fisheye->focus) == key)
                focusPosition = static_cast<double>(j);
            ++key;
        }
        base.push_back(d);
        positions.push_back(static_cast<double>(j));
    }
    if (!a.fisheye) return base;
    const double total = std::accumulate(base.begin(), base.end(), 0.0);
    return fisheyeDurations(base, positions, focusPosition, a.fisheye->distortion, total);
}

}  // namespace tfs::timeline
