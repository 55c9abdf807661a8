#include "tfs/edit/edit_spec.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/core/json_error.h"
#include "tfs/core/mask_ops.h"
#include "tfs/edit/clipping_json.h"
#include "tfs/edit/energy.h"
#include "tfs/optimize/optimizer.h"
#include "tfs/similarity/metric.h"
#include "tfs/tf/tf_io.h"

namespace tfs {
namespace {

using nlohmann::json;

// A JSON whole number within +-bound: only those have an int to become (converting a fraction
// or a number no int holds is undefined; a huge whole number would wrap into range).
bool wholeWithin(const json& v, double bound) {
    return v.is_number_integer() && std::fabs(v.get<double>()) <= bound;
}

class SpecReader {
  public:
    SpecReader(std::filesystem::path base, std::string what)
        : base_(std::move(base)), what_(std::move(what)) {}

    [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
        throw InputError(what_, where.empty() ? problem : where + ": " + problem);
    }

    /// Runs `load` and puts the spec and the field in front of what it throws, so a missing or
    /// bad file reads "spec.json: operations[0].sources[1].tf: /x.json: file not found".
    template <class Load>
    auto referenced(const std::string& where, const std::string& key, Load&& load) const {
        try {
            return load();
        } catch (const InputError& e) {
            fail(field(where, key), e.what());
        }
    }

    static std::string shortNumber(double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%g", v);
        return text;
    }

    static std::string field(const std::string& where, const std::string& key) {
        return where.empty() ? key : where + "." + key;
    }

    void allowOnly(const json& j, const std::string& where, std::set<std::string> keys) const {
        if (!j.is_object()) fail(where, "must be a JSON object");
        for (const auto& [k, v] : j.items())
            if (!keys.count(k)) fail(where, "unknown key '" + k + "'");
    }

    double number(const json& j, const std::string& key, const std::string& where, double fallback,
                  bool required = false) const {
        if (!j.contains(key)) {
            if (required) fail(where, "'" + key + "' is missing");
            return fallback;
        }
        if (!j[key].is_number()) fail(where, "'" + key + "' must be a number");
        return j[key].get<double>();
    }

    /// A number in [lo, hi], or `fallback` when absent.
    double number(const json& j, const std::string& key, const std::string& where, double fallback,
                  double lo, double hi) const {
        const double v = number(j, key, where, fallback);
        if (!(v >= lo && v <= hi))
            fail(where, "'" + key + "' must lie in [" + shortNumber(lo) + ", " + shortNumber(hi) +
                            "], got " + j[key].dump());
        return v;
    }

    /// A whole number in [lo, hi] (named in the message), or `fallback` when absent.
    int integer(const json& j, const std::string& key, const std::string& where, int fallback,
                int lo, int hi) const {
        if (!j.contains(key)) return fallback;
        const json& v = j[key];
        if (!v.is_number() || std::floor(v.get<double>()) != v.get<double>() ||
            v.get<double>() < lo || v.get<double>() > hi)
            fail(where, "'" + key + "' must be a whole number in [" + std::to_string(lo) + ", " +
                            std::to_string(hi) + "], got " + v.dump());
        return static_cast<int>(v.get<double>());
    }

    std::filesystem::path file(const json& j, const std::string& key,
                               const std::string& where) const {
        if (!j.contains(key) || !j[key].is_string() || j[key].get<std::string>().empty())
            fail(where, "'" + key + "' must name a file");
        std::filesystem::path p = j[key].get<std::string>();
        return p.is_absolute() ? p : base_ / p;
    }

    /// `view` is set for a named view (its angles are resolved against the volume later).
    Camera camera(const json& j, const std::string& where, std::optional<NamedView>& view) const {
        allowOnly(
            j, where,
            {"view", "azimuth", "elevation", "roll", "zoom", "perspective", "view_angle", "pan"});
        if (j.contains("view")) {
            if (!j["view"].is_string()) fail(where + ".view", "must be a view name");
            try {
                view = parseNamedView(j["view"].get<std::string>());
            } catch (const InputError& e) {
                fail(where + ".view", e.what());
            }
        }
        Camera c;
        c.azimuth = number(j, "azimuth", where, 0);
        c.elevation = number(j, "elevation", where, 0);
        c.roll = number(j, "roll", where, 0);
        c.zoom = number(j, "zoom", where, 1);
        c.viewAngle = number(j, "view_angle", where, 30);
        if (j.contains("perspective") && j["perspective"].get<bool>())
            c.projection = Projection::Perspective;
        if (!(c.zoom > 0)) fail(where, "'zoom' must be positive");
        if (j.contains("pan")) {
            const json& p = j["pan"];
            if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
                fail(where, "'pan' is [x, y] in bounding radii");
            c.panX = p[0].get<double>();
            c.panY = p[1].get<double>();
        }
        return c;
    }

    /// The rectangle at j[key] as a mask of the w x h edit view.
    Mask rect(const json& j, const std::string& key, const std::string& where, int w, int h) const {
        const json& v = j[key];
        const std::string at = field(where, key);
        if (!v.is_array() || v.size() != 4) fail(at, "a rect is [x, y, width, height]");
        PixelRect r;
        for (int q = 0; q < 4; ++q) {
            if (!wholeWithin(v[q], 65536)) fail(at, "rect values must be whole pixels");
            r[q] = v[q].get<int>();
        }
        return referenced(where, key, [&] { return rectangleMask(w, h, r); });
    }

    Mask mask(const json& j, const std::string& key, const std::string& where, int w, int h) const {
        const auto path = file(j, key, where);
        return referenced(where, key, [&] {
            Mask m = readMaskPng(path);
            if (m.count() == 0) throw InputError(path.string(), "mask selects no pixels");
            if (std::int64_t(m.width) * h != std::int64_t(m.height) * w)
                throw InputError(path.string(), "mask is " + std::to_string(m.width) + "x" +
                                                    std::to_string(m.height) + ", not the " +
                                                    std::to_string(w) + "x" + std::to_string(h) +
                                                    " edit view or a scaling of it");
            return resizeMask(m, w, h);  // a mask drawn on a 512 px view applies at 256 px
        });
    }

    TransferFunction tf(const json& j, const std::string& where,
                        std::filesystem::path& path) const {
        path = file(j, "tf", where);
        return referenced(where, "tf", [&] { return loadTransferFunction(path); });
    }

    EditSource source(const json& j, const std::string& where, const std::string& weightKey,
                      EditRequest& req, std::optional<NamedView>& view) const {
        allowOnly(j, where, {"tf", weightKey, "rect", "mask", "camera", "label"});
        EditSource s;
        std::filesystem::path tfPath;
        s.tf = tf(j, where, tfPath);
        s.label = j.contains("label") ? j["label"].get<std::string>() : tfPath.filename().string();
        s.weight = number(j, weightKey, where, 1.0, weightKey == "alpha");
        if (!(s.weight >= 0.0 && s.weight <= 1.0))
            fail(where, "'" + weightKey + "' " + j[weightKey].dump() + " lies outside [0, 1]");
        const int w = req.render.width, h = req.render.height;
        if (j.contains("rect") && j.contains("mask"))
            fail(where, "give 'rect' or 'mask', not both");
        if (j.contains("rect")) s.mask = rect(j, "rect", where, w, h);
        if (j.contains("mask")) s.mask = mask(j, "mask", where, w, h);
        if (j.contains("camera")) s.camera = camera(j["camera"], where + ".camera", view);
        return s;
    }

    /// `views` gets (source index, view) for each source camera given as a named view.
    EditOperation operation(const json& j, const std::string& where, EditRequest& req,
                            std::vector<std::pair<std::size_t, NamedView>>& views) const {
        if (!j.is_object() || !j.contains("op") || !j["op"].is_string())
            fail(where, "needs \"op\": \"fuse\", \"blend\" or \"delete\"");
        const std::string op = j["op"];
        EditOperation out;
        if (op == "fuse" || op == "blend") {
            allowOnly(j, where, {"op", "sources"});
            out.op = op == "fuse" ? EditOp::Fuse : EditOp::Blend;
            if (!j.contains("sources") || !j["sources"].is_array() || j["sources"].empty())
                fail(where, "'sources' must be a non-empty array");
            for (std::size_t i = 0; i < j["sources"].size(); ++i) {
                std::optional<NamedView> view;
                out.sources.push_back(source(j["sources"][i],
                                             where + ".sources[" + std::to_string(i) + "]",
                                             op == "fuse" ? "vote" : "alpha", req, view));
                if (view) views.emplace_back(i, *view);
            }
            if (out.op == EditOp::Blend && out.sources.size() != 2)
                fail(where, "a blend takes exactly two sources");
            return out;
        }
        if (op == "delete") {
            allowOnly(j, where,
                      {"op", "tf", "remove_mask", "remove_rect", "keep_mask", "keep_rect", "camera",
                       "label"});
            out.op = EditOp::Delete;
            EditSource s;
            std::filesystem::path tfPath;
            s.tf = tf(j, where, tfPath);
            s.label =
                j.contains("label") ? j["label"].get<std::string>() : tfPath.filename().string();
            const int w = req.render.width, h = req.render.height;
            const int given = j.contains("remove_mask") + j.contains("remove_rect") +
                              j.contains("keep_mask") + j.contains("keep_rect");
            if (given != 1)
                fail(where, "give exactly one of remove_mask, remove_rect, keep_mask, keep_rect");
            if (j.contains("remove_mask")) s.mask = mask(j, "remove_mask", where, w, h);
            if (j.contains("remove_rect")) s.mask = rect(j, "remove_rect", where, w, h);
            if (j.contains("keep_mask")) s.mask = invertMask(mask(j, "keep_mask", where, w, h));
            if (j.contains("keep_rect")) s.mask = invertMask(rect(j, "keep_rect", where, w, h));
            if (s.mask->count() == 0)
                fail(where,
                     "the region to remove is empty (the keep "
                     "region covers the whole image)");
            if (s.mask->count() == s.mask->values.size())
                fail(where, "the region to remove covers the whole image, nothing is left to keep");
            if (j.contains("camera")) {
                std::optional<NamedView> view;
                s.camera = camera(j["camera"], where + ".camera", view);
                if (view) views.emplace_back(0, *view);
            }
            out.sources.push_back(std::move(s));
            return out;
        }
        fail(where, "unknown op '" + op + "' (expected fuse, blend or delete)");
    }

    void settings(const json& j, EditRequest& req) const {
        allowOnly(j, "ga",
                  {"population", "crossover", "mutation", "max_generations", "elitism",
                   "stall_generations", "tolerance", "relative_tolerance", "seed", "optimizer",
                   "threads"});
        auto& s = req.optimizerSettings;
        s.population = integer(j, "population", "ga", s.population, 2, 10000);
        s.crossover = number(j, "crossover", "ga", s.crossover, 0.0, 1.0);
        s.mutation = number(j, "mutation", "ga", s.mutation, 0.0, 1.0);
        s.maxGenerations = integer(j, "max_generations", "ga", s.maxGenerations, 0, 100000);
        s.elitism = integer(j, "elitism", "ga", s.elitism, 0, 9999);
        s.stallGenerations = integer(j, "stall_generations", "ga", s.stallGenerations, 0, 100000);
        s.tolerance = number(j, "tolerance", "ga", s.tolerance, 0.0, 1e9);
        s.relativeTolerance = number(j, "relative_tolerance", "ga", s.relativeTolerance, 0.0, 1.0);
        if (j.contains("seed")) {
            // Seeds are whole numbers a double holds exactly (what --seed takes too).
            const json& v = j["seed"];
            if (!v.is_number_integer() || v.get<double>() < 0 || v.get<double>() > 9.007e15)
                fail("ga", "'seed' must be a whole number >= 0, got " + v.dump());
            s.seed = v.get<std::uint64_t>();
        }
        s.threads = integer(j, "threads", "ga", s.threads, 0, 1024);
        if (j.contains("optimizer")) {
            req.optimizer = j["optimizer"].get<std::string>();
            referenced("ga", "optimizer", [&] { return makeOptimizer(req.optimizer); });
        }
    }

  private:
    std::filesystem::path base_;
    std::string what_;
};

}  // namespace

EditSpec parseEditSpec(const std::string& text, const std::filesystem::path& baseDir,
                       const std::string& what, std::optional<int> size) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, or out_of_range for a huge number
        throw InputError(what, "not valid JSON (" + jsonErrorMessage(e.what()) + ")");
    }
    const SpecReader r(baseDir, what);
    r.allowOnly(j, "",
                {"volume", "camera", "size", "tf_kind", "operations", "ga", "metric", "threshold",
                 "background", "linear_steps", "samples_per_voxel", "clipping"});
    EditSpec spec;
    try {
        spec.volume = r.file(j, "volume", "");
        EditRequest& req = spec.request;
        if (j.contains("camera")) req.camera = r.camera(j["camera"], "camera", spec.view);
        if (j.contains("size")) {
            const auto& s = j["size"];
            if (wholeWithin(s, 1e6)) {
                req.render.width = req.render.height = s.get<int>();
            } else if (s.is_array() && s.size() == 2 && wholeWithin(s[0], 1e6) &&
                       wholeWithin(s[1], 1e6)) {
                req.render.width = s[0].get<int>();
                req.render.height = s[1].get<int>();
            } else {
                r.fail("size", "must be N or [width, height]");
            }
            if (req.render.width < 16 || req.render.height < 16 || req.render.width > 4096 ||
                req.render.height > 4096)
                r.fail("size", "must lie between 16 and 4096 pixels");
        }
        if (size) {
            if (*size < 16 || *size > 4096) r.fail("size", "must lie between 16 and 4096 pixels");
            req.render.width = req.render.height = *size;
        }
        req.render.samplesPerVoxel = r.number(j, "samples_per_voxel", "", 2.0, 0.1, 64.0);
        // Clipping is part of the view: sources, candidates and targets all render clipped.
        if (j.contains("clipping"))
            req.render.clipping = parseClipping(j["clipping"].dump(), what + ": clipping");
        if (j.contains("metric")) {
            req.metric = j["metric"].get<std::string>();
            r.referenced("", "metric", [&] { return parseEnergy(req.metric); });
        }
        req.metricOptions.threshold = r.number(j, "threshold", "", req.metricOptions.threshold);
        r.referenced("", "threshold", [&] { validateOptions(req.metricOptions); });
        req.linearSteps = r.integer(j, "linear_steps", "", 0, 0, 101);
        if (req.linearSteps == 1) r.fail("", "'linear_steps' must be 0 (automatic) or 2 to 101");
        if (j.contains("background")) {
            const auto& b = j["background"];
            if (!b.is_array() || b.size() != 3) r.fail("background", "must be [r, g, b] in 0..1");
            for (int q = 0; q < 3; ++q) {
                if (!b[q].is_number() || !(b[q].get<double>() >= 0 && b[q].get<double>() <= 1))
                    r.fail("background", "must be [r, g, b] in 0..1");
                req.render.background[q] = b[q].get<float>();
            }
        }
        spec.tfKind = j.contains("tf_kind") ? j["tf_kind"].get<std::string>() : "1d";
        if (spec.tfKind != "1d" && spec.tfKind != "2d")
            r.fail("tf_kind", "must be \"1d\" or \"2d\", got \"" + spec.tfKind + "\"");
        if (!j.contains("operations") || !j["operations"].is_array() || j["operations"].empty())
            r.fail("operations", "must be a non-empty array");
        for (std::size_t i = 0; i < j["operations"].size(); ++i) {
            std::vector<std::pair<std::size_t, NamedView>> views;
            req.operations.push_back(r.operation(
                j["operations"][i], "operations[" + std::to_string(i) + "]", req, views));
            for (const auto& [source, view] : views) spec.sourceViews.push_back({i, source, view});
        }
        if (j.contains("ga")) r.settings(j["ga"], req);
        for (const auto& op : req.operations)
            for (const auto& s : op.sources)
                if (is2D(s.tf) != (spec.tfKind == "2d"))
                    r.fail("tf_kind", "is \"" + spec.tfKind + "\" but " + s.label + " is a " +
                                          (is2D(s.tf) ? "2D" : "1D") + " TF");
    } catch (const json::exception& e) {
        throw InputError(what, jsonErrorMessage(e.what()));
    }
    return spec;
}

std::string resolveNamedViews(EditSpec& spec, const Volume& volume) {
    if (!spec.hasNamedViews()) return {};
    EditRequest& req = spec.request;
    if (spec.view) req.camera = viewCamera(volume, *spec.view, req.camera);
    for (const EditSpec::SourceView& v : spec.sourceViews) {
        std::optional<Camera>& camera = req.operations[v.operation].sources[v.source].camera;
        camera = viewCamera(volume, v.view, camera.value_or(Camera{}));
    }
    return viewFrameNotice(volume);
}

EditSpec loadEditSpec(const std::filesystem::path& path, std::optional<int> size) {
    const std::string text = readFile(path);
    return parseEditSpec(text, path.parent_path(), path.string(), size);
}

}  // namespace tfs
