#include "tfs/edit/edit_spec.h"

#include <cmath>
#include <cstdint>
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

class SpecReader {
  public:
    SpecReader(std::filesystem::path base, std::string what)
        : base_(std::move(base)), what_(std::move(what)) {}

    [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
        throw InputError(what_, where.empty() ? problem : where + ": " + problem);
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

    Camera camera(const json& j, const std::string& where) const {
        allowOnly(j, where,
                  {"azimuth", "elevation", "roll", "zoom", "perspective", "view_angle", "pan"});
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

    PixelRect rect(const json& j, const std::string& where) const {
        if (!j.is_array() || j.size() != 4) fail(where, "a rect is [x, y, width, height]");
        PixelRect r;
        for (int q = 0; q < 4; ++q) {
            if (!j[q].is_number_integer()) fail(where, "rect values must be whole pixels");
            r[q] = j[q].get<int>();
        }
        return r;
    }

    Mask mask(const json& j, const std::string& key, const std::string& where, int w, int h) const {
        const auto path = file(j, key, where);
        Mask m = readMaskPng(path);
        if (m.count() == 0) throw InputError(path.string(), "mask selects no pixels");
        if (std::int64_t(m.width) * h != std::int64_t(m.height) * w)
            throw InputError(path.string(), "mask is " + std::to_string(m.width) + "x" +
                                                std::to_string(m.height) + ", not the " +
                                                std::to_string(w) + "x" + std::to_string(h) +
                                                " edit view or a scaling of it");
        return resizeMask(m, w, h);  // a mask drawn on a 512 px view applies at 256 px
    }

    EditSource source(const json& j, const std::string& where, const std::string& weightKey,
                      EditRequest& req) const {
        allowOnly(j, where, {"tf", weightKey, "rect", "mask", "camera", "label"});
        EditSource s;
        const auto tfPath = file(j, "tf", where);
        s.tf = loadTransferFunction(tfPath);
        s.label = j.contains("label") ? j["label"].get<std::string>() : tfPath.filename().string();
        s.weight = number(j, weightKey, where, 1.0, weightKey == "alpha");
        if (!(s.weight >= 0.0 && s.weight <= 1.0))
            fail(where, "'" + weightKey + "' " + std::to_string(s.weight) + " lies outside [0, 1]");
        const int w = req.render.width, h = req.render.height;
        if (j.contains("rect") && j.contains("mask"))
            fail(where, "give 'rect' or 'mask', not both");
        if (j.contains("rect")) s.mask = rectangleMask(w, h, rect(j["rect"], where));
        if (j.contains("mask")) s.mask = mask(j, "mask", where, w, h);
        if (j.contains("camera")) s.camera = camera(j["camera"], where + ".camera");
        return s;
    }

    EditOperation operation(const json& j, const std::string& where, EditRequest& req) const {
        if (!j.is_object() || !j.contains("op") || !j["op"].is_string())
            fail(where, "needs \"op\": \"fuse\", \"blend\" or \"delete\"");
        const std::string op = j["op"];
        EditOperation out;
        if (op == "fuse" || op == "blend") {
            allowOnly(j, where, {"op", "sources"});
            out.op = op == "fuse" ? EditOp::Fuse : EditOp::Blend;
            if (!j.contains("sources") || !j["sources"].is_array() || j["sources"].empty())
                fail(where, "'sources' must be a non-empty array");
            for (std::size_t i = 0; i < j["sources"].size(); ++i)
                out.sources.push_back(source(j["sources"][i],
                                             where + ".sources[" + std::to_string(i) + "]",
                                             op == "fuse" ? "vote" : "alpha", req));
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
            const auto tfPath = file(j, "tf", where);
            s.tf = loadTransferFunction(tfPath);
            s.label =
                j.contains("label") ? j["label"].get<std::string>() : tfPath.filename().string();
            const int w = req.render.width, h = req.render.height;
            const int given = j.contains("remove_mask") + j.contains("remove_rect") +
                              j.contains("keep_mask") + j.contains("keep_rect");
            if (given != 1)
                fail(where, "give exactly one of remove_mask, remove_rect, keep_mask, keep_rect");
            if (j.contains("remove_mask")) s.mask = mask(j, "remove_mask", where, w, h);
            if (j.contains("remove_rect"))
                s.mask = rectangleMask(w, h, rect(j["remove_rect"], where));
            if (j.contains("keep_mask")) s.mask = invertMask(mask(j, "keep_mask", where, w, h));
            if (j.contains("keep_rect"))
                s.mask = invertMask(rectangleMask(w, h, rect(j["keep_rect"], where)));
            if (j.contains("camera")) s.camera = camera(j["camera"], where + ".camera");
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
        s.crossover = number(j, "crossover", "ga", s.crossover);
        s.mutation = number(j, "mutation", "ga", s.mutation);
        s.maxGenerations = integer(j, "max_generations", "ga", s.maxGenerations, 0, 100000);
        s.elitism = integer(j, "elitism", "ga", s.elitism, 0, 9999);
        s.stallGenerations = integer(j, "stall_generations", "ga", s.stallGenerations, 0, 100000);
        s.tolerance = number(j, "tolerance", "ga", s.tolerance);
        s.relativeTolerance = number(j, "relative_tolerance", "ga", s.relativeTolerance);
        s.seed = static_cast<std::uint64_t>(number(j, "seed", "ga", double(s.seed)));
        s.threads = integer(j, "threads", "ga", s.threads, 0, 1024);
        if (j.contains("optimizer")) req.optimizer = j["optimizer"].get<std::string>();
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
        if (j.contains("camera")) req.camera = r.camera(j["camera"], "camera");
        if (j.contains("size")) {
            const auto& s = j["size"];
            if (s.is_number_integer()) {
                req.render.width = req.render.height = s.get<int>();
            } else if (s.is_array() && s.size() == 2 && s[0].is_number_integer() &&
                       s[1].is_number_integer()) {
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
        req.render.samplesPerVoxel = r.number(j, "samples_per_voxel", "", 2.0);
        // Clipping is part of the view: sources, candidates and targets all render clipped.
        if (j.contains("clipping"))
            req.render.clipping = parseClipping(j["clipping"].dump(), what + ": clipping");
        if (j.contains("metric")) req.metric = j["metric"].get<std::string>();
        req.metricOptions.threshold = r.number(j, "threshold", "", req.metricOptions.threshold);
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
        for (std::size_t i = 0; i < j["operations"].size(); ++i)
            req.operations.push_back(
                r.operation(j["operations"][i], "operations[" + std::to_string(i) + "]", req));
        if (j.contains("ga")) r.settings(j["ga"], req);
        for (const auto& op : req.operations)
            for (const auto& s : op.sources)
                if (is2D(s.tf) != (spec.tfKind == "2d"))
                    r.fail("tf_kind", "is \"" + spec.tfKind + "\" but " + s.label + " is a " +
                                          (is2D(s.tf) ? "2D" : "1D") + " TF");
    } catch (const json::exception& e) {
        throw InputError(what, jsonErrorMessage(e.what()));
    }
    try {
        (void)parseEnergy(spec.request.metric);
        validateOptions(spec.request.metricOptions);
        (void)makeOptimizer(spec.request.optimizer);
    } catch (const InputError& e) {
        throw InputError(what, e.what());
    }
    return spec;
}

EditSpec loadEditSpec(const std::filesystem::path& path, std::optional<int> size) {
    const std::string text = readFile(path);
    return parseEditSpec(text, path.parent_path(), path.string(), size);
}

}  // namespace tfs
