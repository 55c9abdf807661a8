#include "tfs/tf/presets.h"

#include <algorithm>
#include <cmath>

#include "tfs/core/error.h"

namespace tfs {

namespace {

struct Point {
    double x;  ///< HU, or a fraction of the 1st..99th percentile span for MR
    Rgb rgb;
    double alpha;
};

struct Definition {
    PresetInfo info;
    std::vector<Point> points;
};

// Opacities are per voxel-thick slab (see docs/formats.md), so surfaces need only ~0.3-0.9.
const std::vector<Definition>& definitions() {
    static const std::vector<Definition> defs = {
        {{"ct-bone", "CT bone: skull and skeleton, soft tissue transparent", true},
         {{150, {0.75f, 0.55f, 0.40f}, 0.0},
          {300, {0.90f, 0.80f, 0.65f}, 0.25},
          {700, {0.95f, 0.90f, 0.80f}, 0.9},
          {3071, {1.0f, 1.0f, 1.0f}, 1.0}}},
        {{"ct-skin", "CT skin: the body's surface, opaque", true},
         {{-600, {0.80f, 0.55f, 0.45f}, 0.0},
          {-350, {0.92f, 0.70f, 0.60f}, 0.5},
          {200, {0.95f, 0.78f, 0.68f}, 0.6},
          {3071, {1.0f, 0.95f, 0.90f}, 0.6}}},
        {{"ct-soft-tissue", "CT soft tissue: muscle and organs translucent, fat faint, bone", true},
         {{-300, {0.60f, 0.40f, 0.30f}, 0.0},
          {-100, {0.85f, 0.75f, 0.45f}, 0.01},
          {20, {0.75f, 0.30f, 0.25f}, 0.03},
          {80, {0.85f, 0.40f, 0.35f}, 0.08},
          {150, {0.90f, 0.60f, 0.50f}, 0.02},
          {300, {0.95f, 0.92f, 0.85f}, 0.3},
          {3071, {1.0f, 1.0f, 1.0f}, 0.6}}},
        {{"ct-vessels", "CT angiography: contrast-filled vessels red, bone faint", true},
         {{120, {0.60f, 0.05f, 0.05f}, 0.0},
          {200, {0.85f, 0.15f, 0.10f}, 0.4},
          {450, {0.95f, 0.35f, 0.25f}, 0.6},
          {600, {0.95f, 0.90f, 0.85f}, 0.05},
          {3071, {1.0f, 1.0f, 1.0f}, 0.1}}},
        {{"ct-lung", "CT lung: parenchyma and airways, body and air outside transparent", true},
         {{-1000, {0.30f, 0.30f, 0.40f}, 0.0},
          {-900, {0.70f, 0.55f, 0.60f}, 0.0},
          {-750, {0.85f, 0.60f, 0.60f}, 0.08},
          {-500, {0.95f, 0.80f, 0.75f}, 0.2},
          {-300, {0.95f, 0.85f, 0.80f}, 0.0}}},
        {{"mr-skin", "MR skin: the head's surface (percentile-scaled)", false},
         {{0.04, {0.75f, 0.50f, 0.42f}, 0.0},
          {0.20, {0.92f, 0.72f, 0.60f}, 0.5},
          {1.0, {0.98f, 0.86f, 0.76f}, 0.6}}},
        {{"mr-brain", "MR brain: grey and white matter bright, CSF dark (percentile-scaled)",
          false},
         {{0.30, {0.55f, 0.45f, 0.40f}, 0.0},
          {0.45, {0.80f, 0.65f, 0.60f}, 0.05},
          {0.65, {0.95f, 0.88f, 0.80f}, 0.3},
          {1.0, {1.0f, 0.97f, 0.92f}, 0.5}}},
    };
    return defs;
}

// The p-th percentile of a strided sample of the voxels (exact enough for placing a preset).
double percentile(const Volume& v, double p) {
    std::vector<float> sample;
    const std::size_t step = std::max<std::size_t>(1, v.data.size() / 200000);
    for (std::size_t i = 0; i < v.data.size(); i += step) sample.push_back(v.data[i]);
    if (sample.empty()) return 0.0;
    const auto k = static_cast<std::size_t>(std::clamp(p, 0.0, 1.0) * (sample.size() - 1));
    std::nth_element(sample.begin(), sample.begin() + k, sample.end());
    return sample[k];
}

}  // namespace

const std::vector<PresetInfo>& presetList() {
    static const std::vector<PresetInfo> list = [] {
        std::vector<PresetInfo> l;
        for (const auto& d : definitions()) l.push_back(d.info);
        return l;
    }();
    return list;
}

TransferFunction1D makePreset(const std::string& name, const Volume& volume) {
    for (const auto& d : definitions()) {
        if (d.info.name != name) continue;
        double lo = 0.0, span = 1.0;
        if (!d.info.ct) {
            lo = percentile(volume, 0.01);
            span = std::max(percentile(volume, 0.99) - lo, 1e-6);
        }
        TransferFunction1D tf;
        tf.name = d.info.name;
        for (const Point& p : d.points) {
            const double x = lo + p.x * span;
            tf.color.push_back({x, p.rgb});
            tf.opacity.push_back({x, p.alpha, 0.5, 0.0});
        }
        return tf;
    }
    std::string names;
    for (const auto& d : definitions()) names += (names.empty() ? "" : ", ") + d.info.name;
    throw InputError("unknown preset '" + name + "' (expected " + names + ")");
}

std::string defaultPresetName(const Volume& volume) {
    if (volume.modality == "CT") return "ct-bone";
    if (!volume.modality.empty()) return "mr-skin";
    if (!volume.data.empty() && *std::min_element(volume.data.begin(), volume.data.end()) < -500.0f)
        return "ct-bone";
    return "mr-skin";
}

}  // namespace tfs
