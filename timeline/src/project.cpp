// The project file: JSON in, JSON out, every problem reported with the project and the field.
#include "tfs/timeline/project.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/tf/tf_io.h"

namespace tfs::timeline {

using nlohmann::json;

const char* toString(Role role) { return role == Role::Focus ? "focus" : "context"; }
const char* toString(TweenMethod method) {
    switch (method) {
        case TweenMethod::Linear:
            return "linear";
        case TweenMethod::OptimalTransport:
            return "ot";
        default:
            return "similarity";
    }
}
const char* toString(Easing easing) {
    switch (easing) {
        case Easing::Smoothstep:
            return "smoothstep";
        case Easing::EaseIn:
            return "ease-in";
        case Easing::EaseOut:
            return "ease-out";
        default:
            return "linear";
    }
}

TweenMethod parseMethod(const std::string& name, const std::string& what) {
    if (name == "linear") return TweenMethod::Linear;
    if (name == "ot") return TweenMethod::OptimalTransport;
    if (name == "similarity") return TweenMethod::Similarity;
    throw InputError(what, "unknown method '" + name + "' (expected linear, ot or similarity)");
}

Easing parseEasing(const std::string& name, const std::string& what) {
    for (Easing e : {Easing::Linear, Easing::Smoothstep, Easing::EaseIn, Easing::EaseOut})
        if (name == toString(e)) return e;
    throw InputError(
        what, "unknown easing '" + name + "' (expected linear, smoothstep, ease-in or ease-out)");
}

void validate(const Animation& a, const std::string& what) {
    auto fail = [&](const std::string& field, const std::string& problem) {
        throw InputError(what, field + ": " + problem);
    };
    const int n = static_cast<int>(a.keyframes.size());
    if (n < 2) fail("keyframes", "need at least 2, got " + std::to_string(n));
    if (static_cast<int>(a.segments.size()) != n - 1)
        fail("segments", "need " + std::to_string(n - 1) + " (one per keyframe pair), got " +
                             std::to_string(a.segments.size()));
    if (a.width < 1 || a.height < 1 || a.width > 16384 || a.height > 16384)
        fail("size", "must be 1..16384 pixels");
    // The bounds keep a typo from running for ever or filling the disk: the CLI's --fps takes
    // 1..240 too, and a thousand frames is 33 s of one segment at 30 fps.
    if (!(a.fps >= 1 && a.fps <= 240))
        fail("fps", "must lie in [1, 240], got " + std::to_string(a.fps));
    for (int k = 0; k < n; ++k) {
        const auto& kf = a.keyframes[k];
        const std::string field = "keyframes[" + std::to_string(k) + "]";
        if (!(kf.hold >= 0 && kf.hold <= 3600))
            fail(field + ".hold", "must lie in [0, 3600] seconds");
        if (is2D(kf.tf) != is2D(a.keyframes[0].tf))
            fail(field + ".tf", "mixes 1D and 2D transfer functions");
    }
    for (std::size_t s = 0; s < a.segments.size(); ++s)
        if (a.segments[s].frames < 1 || a.segments[s].frames > kMaxSegmentFrames)
            fail("segments[" + std::to_string(s) + "].frames",
                 "must lie in [1, " + std::to_string(kMaxSegmentFrames) + "], got " +
                     std::to_string(a.segments[s].frames));
    std::vector<bool> used(static_cast<std::size_t>(n), false);
    for (std::size_t m = 0; m < a.lod.size(); ++m) {
        const auto& lod = a.lod[m];
        const std::string field = "lod[" + std::to_string(m) + "]";
        if (lod.merge.size() < 2) fail(field + ".merge", "needs at least 2 keyframes");
        if (lod.votes.size() != lod.merge.size())
            fail(field + ".votes", "needs one vote per merged keyframe");
        for (std::size_t j = 0; j < lod.merge.size(); ++j) {
            const int k = lod.merge[j];
            if (k < 0 || k >= n)
                fail(field + ".merge", "keyframe index " + std::to_string(k) + " out of range 0.." +
                                           std::to_string(n - 1));
            if (j > 0 && k != lod.merge[j - 1] + 1)
                fail(field + ".merge", "indices must be successive");
            if (used[k]) fail(field + ".merge", "keyframe " + std::to_string(k) + " merged twice");
            used[k] = true;
            if (!(lod.votes[j] >= 0 && lod.votes[j] <= 1)) fail(field + ".votes", "must be 0..1");
        }
    }
    if (a.fisheye) {
        if (a.fisheye->focus < 0 || a.fisheye->focus >= n)
            fail("fisheye.focus", "keyframe index " + std::to_string(a.fisheye->focus) +
                                      " out of range 0.." + std::to_string(n - 1));
        if (!(a.fisheye->distortion >= 0)) fail("fisheye.distortion", "must be >= 0");
    }
}

namespace {

Camera parseCamera(const json& j, const std::string& what, const std::string& field,
                   std::optional<NamedView>& view) {
    if (!j.is_object()) throw InputError(what, field + ": must be an object");
    Camera c;
    if (j.contains("view")) {
        if (!j["view"].is_string()) throw InputError(what, field + ".view: must be a view name");
        try {
            view = parseNamedView(j["view"].get<std::string>());
        } catch (const InputError& e) {
            throw InputError(what, field + ".view: " + e.what());
        }
    }
    c.azimuth = j.value("azimuth", 0.0);
    c.elevation = j.value("elevation", 0.0);
    c.roll = j.value("roll", 0.0);
    c.zoom = j.value("zoom", 1.0);
    if (j.value("projection", std::string("orthographic")) == "perspective")
        c.projection = Projection::Perspective;
    c.viewAngle = j.value("view_angle", 30.0);
    if (!(c.zoom > 0)) throw InputError(what, field + ".zoom: must be > 0");
    return c;
}

json cameraJson(const Camera& c, const std::optional<NamedView>& view) {
    json j{{"azimuth", c.azimuth}, {"elevation", c.elevation}, {"roll", c.roll}, {"zoom", c.zoom}};
    if (view) j = {{"view", toString(*view)}, {"zoom", c.zoom}};
    if (c.projection == Projection::Perspective) {
        j["projection"] = "perspective";
        j["view_angle"] = c.viewAngle;
    }
    return j;
}

std::filesystem::path resolve(const std::filesystem::path& folder, const std::string& p) {
    const std::filesystem::path path(p);
    return path.is_absolute() ? path : (folder / path).lexically_normal();
}

std::string relativeTo(const std::filesystem::path& p, const std::filesystem::path& folder) {
    if (folder.empty()) return p.string();
    const auto rel = std::filesystem::absolute(p).lexically_normal().lexically_relative(
        std::filesystem::absolute(folder).lexically_normal());
    return rel.empty() ? p.string() : rel.generic_string();
}

Keyframe parseKeyframe(const json& j, const std::filesystem::path& folder, const std::string& what,
                       const std::string& field) {
    if (!j.is_object() || !j.contains("tf")) throw InputError(what, field + ": needs a \"tf\"");
    Keyframe kf;
    const json& tf = j["tf"];
    if (tf.is_string()) {
        kf.tfPath = resolve(folder, tf.get<std::string>());
        if (!std::filesystem::exists(kf.tfPath))
            throw InputError(what, field + ".tf: file '" + kf.tfPath.string() + "' not found");
        try {
            kf.tf = loadTransferFunction(kf.tfPath);
        } catch (const InputError& e) {
            throw InputError(what, field + ".tf: " + e.what());
        }
    } else {
        kf.tf = parseTransferFunction(tf.dump(), what + ": " + field + ".tf");
    }
    kf.hold = j.value("hold", 0.0);
    const std::string role = j.value("role", std::string("context"));
    if (role == "focus")
        kf.role = Role::Focus;
    else if (role != "context")
        throw InputError(what, field + ".role: '" + role + "' (expected focus or context)");
    kf.label = j.value("label", kf.tfPath.empty() ? std::string() : kf.tfPath.stem().string());
    if (j.contains("camera"))
        kf.camera = parseCamera(j["camera"], what, field + ".camera", kf.view);
    return kf;
}

}  // namespace

std::string resolveNamedViews(Animation& animation, const Volume& volume) {
    bool used = false;
    if (animation.view) {
        animation.camera = viewCamera(volume, *animation.view, animation.camera);
        used = true;
    }
    for (Keyframe& kf : animation.keyframes)
        if (kf.view && kf.camera) {
            kf.camera = viewCamera(volume, *kf.view, *kf.camera);
            used = true;
        }
    return used ? viewFrameNotice(volume) : std::string();
}

Animation parseProject(const std::string& text, const std::filesystem::path& folder,
                       const std::string& what) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw InputError(what, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) throw InputError(what, "a project must be a JSON object");
    try {
        const int version = j.value("version", 1);
        if (version > kProjectVersion)
            throw InputError(what, "version " + std::to_string(version) +
                                       " was made by a newer tfstudio (this one reads up to " +
                                       std::to_string(kProjectVersion) + ")");
        Animation a;
        if (!j.contains("volume") || !j["volume"].is_string())
            throw InputError(what, "volume: a file name is required");
        a.volume = resolve(folder, j["volume"].get<std::string>());
        if (j.contains("camera")) a.camera = parseCamera(j["camera"], what, "camera", a.view);
        if (j.contains("size")) {
            const json& s = j["size"];
            if (s.is_number_integer())
                a.width = a.height = s.get<int>();
            else if (s.is_array() && s.size() == 2) {
                a.width = s[0].get<int>();
                a.height = s[1].get<int>();
            } else
                throw InputError(what, "size: expected N or [width, height]");
        }
        a.fps = j.value("fps", 30.0);
        if (!j.contains("keyframes") || !j["keyframes"].is_array())
            throw InputError(what, "keyframes: an array is required");
        for (std::size_t k = 0; k < j["keyframes"].size(); ++k)
            a.keyframes.push_back(parseKeyframe(j["keyframes"][k], folder, what,
                                                "keyframes[" + std::to_string(k) + "]"));
        const json segments = j.value("segments", json::array());
        for (std::size_t s = 0; s < segments.size(); ++s) {
            const std::string field = "segments[" + std::to_string(s) + "]";
            Segment seg;
            seg.method = parseMethod(segments[s].value("method", std::string("similarity")),
                                     what + ": " + field + ".method");
            if (segments[s].contains("frames")) {
                const json& f = segments[s]["frames"];
                if (!f.is_number_integer() ||
                    std::fabs(f.get<double>()) > double(kMaxSegmentFrames) * 10)
                    throw InputError(what, field + ".frames: must be a whole number in [1, " +
                                               std::to_string(kMaxSegmentFrames) + "]");
                seg.frames = f.get<int>();
            }
            seg.easing = parseEasing(segments[s].value("easing", std::string("linear")),
                                     what + ": " + field + ".easing");
            a.segments.push_back(seg);
        }
        for (const json& m : j.value("lod", json::array())) {
            LodMerge lod;
            lod.merge = m.value("merge", std::vector<int>{});
            lod.votes = m.value("votes", std::vector<double>(lod.merge.size(), 1.0));
            a.lod.push_back(lod);
        }
        if (j.contains("fisheye")) {
            Fisheye f;
            f.focus = j["fisheye"].value("focus", 0);
            f.distortion = j["fisheye"].value("distortion", 3.0);
            a.fisheye = f;
        }
        validate(a, what);
        return a;
    } catch (const json::exception& e) {
        throw InputError(what, std::string("wrong type: ") + e.what());
    }
}

Animation loadProject(const std::filesystem::path& path) {
    const std::string text = readFile(path);
    return parseProject(text, path.parent_path().empty() ? "." : path.parent_path(), path.string());
}

std::string serializeProject(const Animation& a, const std::filesystem::path& folder) {
    json j{{"version", kProjectVersion},
           {"volume", relativeTo(a.volume, folder)},
           {"camera", cameraJson(a.camera, a.view)},
           {"size", json::array({a.width, a.height})},
           {"fps", a.fps}};
    json keyframes = json::array();
    for (const auto& kf : a.keyframes) {
        json k{{"hold", kf.hold}, {"role", toString(kf.role)}, {"label", kf.label}};
        k["tf"] = kf.tfPath.empty() ? json::parse(serializeTransferFunction(kf.tf))
                                    : json(relativeTo(kf.tfPath, folder));
        if (kf.camera) k["camera"] = cameraJson(*kf.camera, kf.view);
        keyframes.push_back(k);
    }
    j["keyframes"] = keyframes;
    json segments = json::array();
    for (const auto& s : a.segments)
        segments.push_back(
            {{"method", toString(s.method)}, {"frames", s.frames}, {"easing", toString(s.easing)}});
    j["segments"] = segments;
    json lod = json::array();
    for (const auto& m : a.lod) lod.push_back({{"merge", m.merge}, {"votes", m.votes}});
    if (!lod.empty()) j["lod"] = lod;
    if (a.fisheye)
        j["fisheye"] = {{"focus", a.fisheye->focus}, {"distortion", a.fisheye->distortion}};
    return j.dump(2) + "\n";
}

void saveProject(const std::filesystem::path& path, const Animation& a) {
    validate(a, path.string());
    const auto folder =
        path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    writeFileAtomic(path, serializeProject(a, folder));
}

}  // namespace tfs::timeline
