// The project file: JSON in, JSON out, every problem reported with the project and the field.
#include "tfs/timeline/project.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/core/json_error.h"
#include "tfs/edit/clipping_json.h"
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
    validate(a.tracks, animationEnd(a), what);
}

std::vector<double> keyTimes(const Animation& a) {
    std::vector<double> t{0.0};
    for (std::size_t k = 0; k + 1 < a.keyframes.size() && k < a.segments.size(); ++k)
        t.push_back(t.back() + a.keyframes[k].hold + a.segments[k].frames / a.fps);
    return t;
}

double animationEnd(const Animation& a) {
    if (a.keyframes.empty()) return 0.0;
    const std::vector<double> t = keyTimes(a);
    // The last key's frame shows for 1 / fps plus its hold like every key's: the exported
    // video (the sum of frameDurations) lasts until then, not until that frame starts.
    return t.back() + a.keyframes[t.size() - 1].hold + 1.0 / a.fps;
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
    const std::string projection = j.value("projection", std::string("orthographic"));
    if (projection == "perspective")
        c.projection = Projection::Perspective;
    else if (projection != "orthographic")
        throw InputError(what, field + ".projection: '" + projection +
                                   "' (expected orthographic or perspective)");
    c.viewAngle = j.value("view_angle", 30.0);
    if (!(c.zoom > 0)) throw InputError(what, field + ".zoom: must be > 0");
    if (j.contains("pan")) {
        const json& p = j["pan"];
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
            !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
            throw InputError(what, field + ".pan: must be [x, y] in bounding radii");
        c.panX = p[0].get<double>();
        c.panY = p[1].get<double>();
    }
    return c;
}

// Indices and counts: whole numbers only (a 1.5 would be truncated to 1 without a word).
// A JSON whole number within +-bound: only those have an int to become (converting a fraction
// or a number no int holds is undefined; a huge whole number would wrap into range).
bool wholeWithin(const json& v, double bound) {
    return v.is_number_integer() && std::fabs(v.get<double>()) <= bound;
}

std::vector<int> wholeNumbers(const json& object, const char* key, const std::string& what,
                              const std::string& field) {
    std::vector<int> out;
    if (!object.contains(key)) return out;
    const json& list = object[key];
    if (!list.is_array()) throw InputError(what, field + "." + key + ": must be an array");
    for (const json& x : list) {
        if (!wholeWithin(x, 1e6))
            throw InputError(what,
                             field + "." + key + ": must hold keyframe indices, got " + x.dump());
        out.push_back(x.get<int>());
    }
    return out;
}

json cameraJson(const Camera& c, const std::optional<NamedView>& view = std::nullopt) {
    json j{{"azimuth", c.azimuth}, {"elevation", c.elevation}, {"roll", c.roll}, {"zoom", c.zoom}};
    if (view) j = {{"view", toString(*view)}, {"zoom", c.zoom}};
    if (c.panX != 0.0 || c.panY != 0.0) j["pan"] = {c.panX, c.panY};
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

// Version 1: keyframes and the segments between them with frame counts (migrated on reading:
// the key times follow from frames, fps and holds, see keyTimes).
void parseV1Keyframes(const json& j, const std::filesystem::path& folder, const std::string& what,
                      Animation& a) {
    if (!j.contains("keyframes") || !j["keyframes"].is_array())
        throw InputError(what, "keyframes: an array is required");
    for (std::size_t k = 0; k < j["keyframes"].size(); ++k)
        a.keyframes.push_back(
            parseKeyframe(j["keyframes"][k], folder, what, "keyframes[" + std::to_string(k) + "]"));
    // A reference, not a copy: a copy would lose the path JSON_DIAGNOSTICS reports.
    static const json kNoSegments = json::array();
    const json& segments = j.contains("segments") ? j["segments"] : kNoSegments;
    for (std::size_t s = 0; s < segments.size(); ++s) {
        const std::string field = "segments[" + std::to_string(s) + "]";
        Segment seg;
        seg.method = parseMethod(segments[s].value("method", std::string("similarity")),
                                 what + ": " + field + ".method");
        if (segments[s].contains("frames")) {
            const json& f = segments[s]["frames"];
            if (!wholeWithin(f, double(kMaxSegmentFrames) * 10))
                throw InputError(what, field + ".frames: must be a whole number in [1, " +
                                           std::to_string(kMaxSegmentFrames) + "]");
            seg.frames = f.get<int>();
        }
        seg.easing = parseEasing(segments[s].value("easing", std::string("linear")),
                                 what + ": " + field + ".easing");
        a.segments.push_back(seg);
    }
}

double keyTime(const json& j, const std::string& what, const std::string& field) {
    if (!j.is_object() || !j.contains("time") || !j["time"].is_number())
        throw InputError(what, field + ".time: a number of seconds is required");
    const double t = j["time"].get<double>();
    if (!std::isfinite(t)) throw InputError(what, field + ".time: must be finite");
    return t;
}

Easing keyEasing(const json& j, const std::string& what, const std::string& field) {
    return parseEasing(j.value("easing", std::string("linear")), what + ": " + field + ".easing");
}

// Version 2's TF track: keys at times become keyframes and the segments between them.
void parseTfTrack(const json& keys, const std::filesystem::path& folder, const std::string& what,
                  Animation& a) {
    if (!keys.is_array()) throw InputError(what, "tracks.tf: an array of keys is required");
    std::vector<double> times;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const std::string field = "tracks.tf[" + std::to_string(k) + "]";
        times.push_back(keyTime(keys[k], what, field));
        a.keyframes.push_back(parseKeyframe(keys[k], folder, what, field));
        if (k == 0 && times[0] != 0.0)
            throw InputError(what, field + ".time: the TF track starts at 0 s");
        if (k > 0 && times[k] == times[k - 1])
            throw InputError(what, field + ".time: two keys at one time on one track");
        if (k > 0 && times[k] < times[k - 1])
            throw InputError(what, field + ".time: keys must be in time order");
        if (k + 1 < keys.size()) {
            Segment seg;
            seg.method = parseMethod(keys[k].value("method", std::string("similarity")),
                                     what + ": " + field + ".method");
            seg.easing = keyEasing(keys[k], what, field);
            a.segments.push_back(seg);
        }
    }
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        // The segment's steps: the time to the next key, less this key's hold, in frames.
        const double frames = (times[k + 1] - times[k] - a.keyframes[k].hold) * a.fps;
        const std::string field = "tracks.tf[" + std::to_string(k + 1) + "].time";
        if (!(frames >= 0.5))
            throw InputError(what, field +
                                       ": less than one frame after the previous key and "
                                       "its hold");
        if (frames > kMaxSegmentFrames + 0.5)
            throw InputError(what, field + ": more than " + std::to_string(kMaxSegmentFrames) +
                                       " frames after the previous key");
        a.segments[k].frames = static_cast<int>(std::lround(frames));
    }
}

Turntable parseTurntable(const json& tt, const std::string& what, const std::string& field) {
    if (!tt.is_object() || !tt.contains("axis") || !tt["axis"].is_array() || tt["axis"].size() != 3)
        throw InputError(what, field + ": needs \"axis\": [x, y, z]");
    Turntable turn;
    for (int q = 0; q < 3; ++q) {
        if (!tt["axis"][q].is_number()) throw InputError(what, field + ".axis: must be numbers");
        turn.axis[q] = tt["axis"][q].get<double>();
    }
    const double len = std::sqrt(turn.axis[0] * turn.axis[0] + turn.axis[1] * turn.axis[1] +
                                 turn.axis[2] * turn.axis[2]);
    if (!std::isfinite(len) || !(len > 1e-12))
        throw InputError(what, field + ".axis: must be a non-zero vector");
    for (double& c : turn.axis) c /= len;
    turn.degrees = tt.value("degrees", 360.0);
    if (!std::isfinite(turn.degrees)) throw InputError(what, field + ".degrees: must be finite");
    return turn;
}

const json& trackArray(const json& t, const std::string& name, const std::string& what) {
    const json& keys = t[name];
    if (!keys.is_array())
        throw InputError(what, "tracks." + name + ": an array of keys is required");
    return keys;
}

void parseTracks(const json& t, const std::string& what, Animation& a) {
    for (const auto& [k, v] : t.items())
        if (k != "tf" && k != "camera" && k != "clipping" && k != "captions")
            throw InputError(what, "tracks: unknown track '" + k +
                                       "' (expected tf, camera, clipping, captions)");
    if (t.contains("camera")) {
        const json& keys = trackArray(t, "camera", what);
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const std::string field = "tracks.camera[" + std::to_string(k) + "]";
            CameraKey key;
            key.time = keyTime(keys[k], what, field);
            key.easing = keyEasing(keys[k], what, field);
            // A key without a camera continues the previous one: turned by its turntable, or
            // as it was.
            key.continues = !keys[k].contains("camera");
            if (!key.continues) {
                key.camera = parseCamera(keys[k]["camera"], what, field + ".camera", key.view);
            } else if (k == 0) {
                key.camera = a.camera;
            } else {
                const CameraKey& prev = a.tracks.camera.back();
                key.camera = prev.turntable ? rotateCamera(prev.camera, prev.turntable->axis,
                                                           prev.turntable->degrees)
                                            : prev.camera;
            }
            if (keys[k].contains("turntable"))
                key.turntable = parseTurntable(keys[k]["turntable"], what, field + ".turntable");
            a.tracks.camera.push_back(key);
        }
    }
    if (t.contains("clipping")) {
        const json& keys = trackArray(t, "clipping", what);
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const std::string field = "tracks.clipping[" + std::to_string(k) + "]";
            ClippingKey key;
            key.time = keyTime(keys[k], what, field);
            key.easing = keyEasing(keys[k], what, field);
            key.clipping = parseClipping(keys[k].value("clipping", json::object()).dump(),
                                         what + ": " + field + ".clipping");
            a.tracks.clipping.push_back(key);
        }
    }
    if (t.contains("captions")) {
        const json& keys = trackArray(t, "captions", what);
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const std::string field = "tracks.captions[" + std::to_string(k) + "]";
            CaptionKey key;
            key.time = keyTime(keys[k], what, field);
            key.duration = keys[k].value("duration", 2.0);
            key.text = keys[k].value("text", std::string());
            a.tracks.captions.push_back(key);
        }
    }
}

json clippingJson(const Clipping& c) { return json::parse(serializeClipping(c)); }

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
    // In order: a key without a camera of its own continues the (resolved) one before it.
    std::vector<CameraKey>& keys = animation.tracks.camera;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        CameraKey& key = keys[k];
        if (key.view) {
            key.camera = viewCamera(volume, *key.view, key.camera);
            used = true;
        } else if (key.continues) {
            const CameraKey* prev = k > 0 ? &keys[k - 1] : nullptr;
            key.camera = !prev             ? animation.camera
                         : prev->turntable ? rotateCamera(prev->camera, prev->turntable->axis,
                                                          prev->turntable->degrees)
                                           : prev->camera;
        }
    }
    return used ? viewFrameNotice(volume) : std::string();
}

Animation parseProject(const std::string& text, const std::filesystem::path& folder,
                       const std::string& what) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw InputError(what, "not valid JSON: " + jsonErrorMessage(e.what()));
    }
    if (!j.is_object()) throw InputError(what, "a project must be a JSON object");
    try {
        const json& v = j.contains("version") ? j["version"] : json(1);
        if (!v.is_number_integer() || v.get<double>() < 1)
            throw InputError(what, "version: must be a whole number >= 1, got " + v.dump());
        const double version = v.get<double>();
        if (version > kProjectVersion)
            throw InputError(what, "version " + v.dump() +
                                       " was made by a newer tfstudio (this one reads up to " +
                                       std::to_string(kProjectVersion) + ")");
        Animation a;
        if (!j.contains("volume") || !j["volume"].is_string())
            throw InputError(what, "volume: a file name is required");
        a.volume = resolve(folder, j["volume"].get<std::string>());
        if (j.contains("camera")) a.camera = parseCamera(j["camera"], what, "camera", a.view);
        if (j.contains("size")) {
            // validate() then names the allowed range.
            const json& s = j["size"];
            if (wholeWithin(s, 1e6))
                a.width = a.height = s.get<int>();
            else if (s.is_array() && s.size() == 2 && wholeWithin(s[0], 1e6) &&
                     wholeWithin(s[1], 1e6)) {
                a.width = s[0].get<int>();
                a.height = s[1].get<int>();
            } else
                throw InputError(what, "size: expected N or [width, height] in whole pixels");
        }
        a.fps = j.value("fps", 30.0);
        if (!(a.fps >= 1 && a.fps <= 240))
            throw InputError(what, "fps: must lie in [1, 240], got " + std::to_string(a.fps));
        if (version >= 2) {
            if (!j.contains("tracks") || !j["tracks"].is_object() || !j["tracks"].contains("tf"))
                throw InputError(what, "tracks.tf: version 2 needs a TF track");
            if (j.contains("keyframes") || j.contains("segments"))
                throw InputError(what, "keyframes: version 2 keeps them in tracks.tf");
            parseTfTrack(j["tracks"]["tf"], folder, what, a);
            parseTracks(j["tracks"], what, a);
        } else {
            parseV1Keyframes(j, folder, what, a);
        }
        // References, not copies: a copy would lose the path JSON_DIAGNOSTICS reports.
        static const json kNone = json::array();
        for (const json& m : j.contains("lod") ? j["lod"] : kNone) {
            LodMerge lod;
            lod.merge = wholeNumbers(m, "merge", what, "lod[" + std::to_string(a.lod.size()) + "]");
            lod.votes = m.value("votes", std::vector<double>(lod.merge.size(), 1.0));
            a.lod.push_back(lod);
        }
        if (j.contains("fisheye")) {
            Fisheye f;
            const json& focus = j["fisheye"].contains("focus") ? j["fisheye"]["focus"] : json(0);
            if (!wholeWithin(focus, 1e6))
                throw InputError(what,
                                 "fisheye.focus: must be a keyframe index, got " + focus.dump());
            f.focus = focus.get<int>();
            f.distortion = j["fisheye"].value("distortion", 3.0);
            a.fisheye = f;
        }
        validate(a, what);
        return a;
    } catch (const json::exception& e) {
        throw InputError(what, jsonErrorMessage(e.what()));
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
    const std::vector<double> times = keyTimes(a);
    json tf = json::array();
    for (std::size_t k = 0; k < a.keyframes.size(); ++k) {
        const Keyframe& kf = a.keyframes[k];
        json key{{"time", k < times.size() ? times[k] : 0.0},
                 {"hold", kf.hold},
                 {"role", toString(kf.role)},
                 {"label", kf.label}};
        key["tf"] = kf.tfPath.empty() ? json::parse(serializeTransferFunction(kf.tf))
                                      : json(relativeTo(kf.tfPath, folder));
        if (kf.camera) key["camera"] = cameraJson(*kf.camera, kf.view);
        if (k < a.segments.size()) {
            key["method"] = toString(a.segments[k].method);
            key["easing"] = toString(a.segments[k].easing);
        }
        tf.push_back(key);
    }
    json tracks{{"tf", tf}};
    if (!a.tracks.camera.empty()) {
        json keys = json::array();
        for (const CameraKey& c : a.tracks.camera) {
            json key{{"time", c.time},
                     {"camera", cameraJson(c.camera, c.view)},
                     {"easing", toString(c.easing)}};
            if (c.turntable)
                key["turntable"] = {{"axis", c.turntable->axis}, {"degrees", c.turntable->degrees}};
            keys.push_back(key);
        }
        tracks["camera"] = keys;
    }
    if (!a.tracks.clipping.empty()) {
        json keys = json::array();
        for (const ClippingKey& c : a.tracks.clipping)
            keys.push_back({{"time", c.time},
                            {"clipping", clippingJson(c.clipping)},
                            {"easing", toString(c.easing)}});
        tracks["clipping"] = keys;
    }
    if (!a.tracks.captions.empty()) {
        json keys = json::array();
        for (const CaptionKey& c : a.tracks.captions)
            keys.push_back({{"time", c.time}, {"duration", c.duration}, {"text", c.text}});
        tracks["captions"] = keys;
    }
    j["tracks"] = tracks;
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
