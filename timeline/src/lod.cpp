#include "tfs/timeline/lod.h"

#include <algorithm>

#include "tfs/core/error.h"
#include "tfs/edit/edit.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {

void replaceRun(Animation& a, int first, int last, Keyframe merged) {
    const int n = static_cast<int>(a.keyframes.size());
    if (first < 0 || last >= n || first >= last)
        throw InputError("lod", "merge run " + std::to_string(first) + ".." + std::to_string(last) +
                                    " is not inside 0.." + std::to_string(n - 1));
    a.keyframes.erase(a.keyframes.begin() + first, a.keyframes.begin() + last + 1);
    a.keyframes.insert(a.keyframes.begin() + first, std::move(merged));
    // Segments first..last-1 lie inside the run.
    a.segments.erase(a.segments.begin() + first, a.segments.begin() + last);
    if (a.fisheye) {
        int& f = a.fisheye->focus;
        if (f > last)
            f -= last - first;
        else if (f >= first)
            f = first;
    }
}

Keyframe fuseKeyframes(const PreparedVolume& volume, const Animation& a, const LodMerge& merge,
                       const OptimizerSettings& optimizer, const std::string& metric) {
    EditRequest req;
    req.camera = a.camera;
    req.render = renderSettings(a);
    req.metric = metric;
    req.optimizerSettings = optimizer;
    EditOperation op{EditOp::Fuse, {}};
    Keyframe out;
    out.hold = 0;
    std::string label;
    for (std::size_t j = 0; j < merge.merge.size(); ++j) {
        const Keyframe& kf = a.keyframes.at(static_cast<std::size_t>(merge.merge[j]));
        EditSource s;
        s.label = kf.label;
        s.tf = kf.tf;
        s.weight = merge.votes.at(j);
        s.camera = kf.camera;
        op.sources.push_back(s);
        out.hold += kf.hold;
        if (kf.role == Role::Focus) out.role = Role::Focus;
        label += (j ? "+" : "") + kf.label;
    }
    req.operations.push_back(op);
    out.tf = runEdit(volume, req).tf;
    out.label = label;
    return out;
}

void applyLod(Animation& a, const PreparedVolume& volume, const OptimizerSettings& optimizer,
              const std::string& metric) {
    validate(a, "lod");
    std::vector<LodMerge> merges = a.lod;
    std::sort(merges.begin(), merges.end(),
              [](const LodMerge& x, const LodMerge& y) { return x.merge[0] > y.merge[0]; });
    for (const LodMerge& m : merges)
        replaceRun(a, m.merge.front(), m.merge.back(),
                   fuseKeyframes(volume, a, m, optimizer, metric));
    a.lod.clear();
}

}  // namespace tfs::timeline
