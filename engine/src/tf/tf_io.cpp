#include "tfs/tf/tf_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "tf_projection.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/core/json_error.h"

namespace tfs {

namespace {

using Json = nlohmann::ordered_json;

constexpr int kExtensionVersion = 1;

[[noreturn]] void fail(const std::string& what, const std::string& problem) {
    throw InputError(what, problem);
}

std::string shortDump(const Json& j) {
    std::string s = j.dump();
    return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

// JSON has no NaN or infinity literal; strings such as "NaN" and nulls land here as non-numbers.
double number(const Json& j, const std::string& what, const std::string& where) {
    if (!j.is_number()) fail(what, where + " is not a number (" + shortDump(j) + ")");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(what, where + " is not a finite number");
    return v;
}

const Json& member(const Json& obj, const char* key, const std::string& what,
                   const std::string& where) {
    auto it = obj.find(key);
    if (it == obj.end()) fail(what, where + " has no \"" + key + "\"");
    return *it;
}

std::string stringMember(const Json& obj, const char* key, const std::string& fallback,
                         const std::string& what) {
    auto it = obj.find(key);
    if (it == obj.end()) return fallback;
    if (!it->is_string()) fail(what, std::string("\"") + key + "\" is not a string");
    return it->get<std::string>();
}

std::vector<double> numberArray(const Json& j, const char* key, const std::string& what) {
    const std::string name = std::string("\"") + key + "\"";
    if (!j.is_array()) fail(what, name + " is not an array");
    std::vector<double> out;
    out.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i)
        out.push_back(number(j[i], what, name + "[" + std::to_string(i) + "]"));
    return out;
}

TransferFunction1D read1D(const Json& preset, const std::string& what) {
    TransferFunction1D tf;
    tf.name = stringMember(preset, "Name", tf.name, what);
    tf.colorSpace = stringMember(preset, "ColorSpace", tf.colorSpace, what);
    if (!preset.contains("RGBPoints")) {
        const bool indexed = preset.contains("IndexedColors");
        fail(what, std::string("not a colour-map preset: no \"RGBPoints\"") +
                       (indexed ? " (indexed-colour presets are not supported)" : ""));
    }
    const std::vector<double> rgb = numberArray(preset["RGBPoints"], "RGBPoints", what);
    if (rgb.empty() || rgb.size() % 4 != 0)
        fail(what, "\"RGBPoints\" holds " + std::to_string(rgb.size()) +
                       " numbers; it needs a non-zero multiple of 4 (x, r, g, b)");
    for (std::size_t i = 0; i < rgb.size(); i += 4)
        tf.color.push_back({rgb[i],
                            {static_cast<float>(rgb[i + 1]), static_cast<float>(rgb[i + 2]),
                             static_cast<float>(rgb[i + 3])}});
    if (!preset.contains("Points")) {
        // Documented: no opacity in the preset means fully opaque over the colour range.
        tf.opacity = {{tf.color.front().x, 1.0}, {tf.color.back().x, 1.0}};
    } else {
        const std::vector<double> pts = numberArray(preset["Points"], "Points", what);
        if (pts.empty() || pts.size() % 2 != 0)
            fail(what, "\"Points\" holds " + std::to_string(pts.size()) +
                           " numbers; it needs a non-zero multiple of 4 (x, opacity, midpoint, "
                           "sharpness) or of 2 (x, opacity)");
        const std::size_t stride = pts.size() % 4 == 0 ? 4 : 2;
        for (std::size_t i = 0; i < pts.size(); i += stride)
            tf.opacity.push_back({pts[i], pts[i + 1], stride == 4 ? pts[i + 2] : 0.5,
                                  stride == 4 ? pts[i + 3] : 0.0});
    }
    return tf;
}

TransferFunction2D read2D(const Json& preset, const Json& ext, const std::string& what) {
    TransferFunction2D tf;
    tf.name = stringMember(preset, "Name", tf.name, what);
    const Json& widgets = member(ext, "widgets", what, "\"tfstudio\"");
    if (!widgets.is_array()) fail(what, "\"tfstudio\".\"widgets\" is not an array");
    for (std::size_t i = 0; i < widgets.size(); ++i) {
        const Json& w = widgets[i];
        const std::string where = "widget " + std::to_string(i);
        if (!w.is_object()) fail(what, where + " is not an object");
        auto field = [&](const char* key) {
            return number(member(w, key, what, where), what, where + " \"" + key + "\"");
        };
        TriangleWidget tw;
        tw.value = field("value");
        tw.width = field("width");
        tw.height = field("height");
        tw.baseWidth = w.contains("baseWidth") ? field("baseWidth") : 0.0;
        tw.maxOpacity = field("opacity");
        const Json& color = member(w, "color", what, where);
        if (!color.is_array() || color.size() != 3)
            fail(what, where + " \"color\" is not an array of 3 numbers");
        for (int c = 0; c < 3; ++c)
            tw.rgb[c] = static_cast<float>(
                number(color[c], what, where + " \"color\"[" + std::to_string(c) + "]"));
        tf.widgets.push_back(tw);
    }
    return tf;
}

TransferFunction readPreset(const Json& preset, const std::string& what) {
    auto ext = preset.find("tfstudio");
    if (ext == preset.end()) return read1D(preset, what);
    if (!ext->is_object()) fail(what, "\"tfstudio\" is not an object");
    const double version =
        number(member(*ext, "version", what, "\"tfstudio\""), what, "\"tfstudio\".\"version\"");
    if (version != kExtensionVersion)
        fail(what, "\"tfstudio\" extension version " + shortDump((*ext)["version"]) +
                       " is not supported (this build reads version 1)");
    const std::string kind = stringMember(*ext, "kind", "1d", what);
    if (kind == "2d") return read2D(preset, *ext, what);
    if (kind == "1d") return read1D(preset, what);
    fail(what, "\"tfstudio\".\"kind\" \"" + kind + "\" is unknown (expected \"1d\" or \"2d\")");
}

// A float written as the shortest decimal that reads back as the same float ("0.3", not
// "0.30000001192092896"). The detour through double can double-round (one float in [0, 1]
// does), in which case the float's exact value is written instead.
Json floatJson(float f) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf - 1, f);
    *res.ptr = '\0';
    const double d = std::strtod(buf, nullptr);
    return static_cast<float>(d) == f ? Json(d) : Json(static_cast<double>(f));
}

void appendColor(Json& arr, double x, const Rgb& rgb) {
    arr.push_back(x);
    for (float c : rgb) arr.push_back(floatJson(c));
}

void appendOpacity(Json& arr, const OpacityPoint& p) {
    arr.push_back(p.x);
    arr.push_back(p.alpha);
    arr.push_back(p.midpoint);
    arr.push_back(p.sharpness);
}

Json write1D(const TransferFunction1D& tf) {
    Json out = Json::object();
    out["Name"] = tf.name;
    out["ColorSpace"] = tf.colorSpace;
    Json& rgb = out["RGBPoints"] = Json::array();
    for (const ColorPoint& p : tf.color) appendColor(rgb, p.x, p.rgb);
    Json& pts = out["Points"] = Json::array();
    for (const OpacityPoint& p : tf.opacity) appendOpacity(pts, p);
    return out;
}

Json write2D(const TransferFunction2D& tf) {
    // ParaView ignores the extension key; the 1D projection gives it something sensible to show.
    TransferFunction1D proj = detail::projectTo1D(tf);
    proj.name = tf.name;
    Json out = write1D(proj);
    Json widgets = Json::array();
    for (const TriangleWidget& w : tf.widgets) {
        Json j = Json::object();
        j["value"] = w.value;
        j["width"] = w.width;
        j["height"] = w.height;
        j["baseWidth"] = w.baseWidth;
        j["color"] = Json::array({floatJson(w.rgb[0]), floatJson(w.rgb[1]), floatJson(w.rgb[2])});
        j["opacity"] = w.maxOpacity;
        widgets.push_back(std::move(j));
    }
    out["tfstudio"] = {{"version", kExtensionVersion}, {"kind", "2d"}, {"widgets", widgets}};
    return out;
}

// nlohmann's messages read "[json.exception.parse_error.101] parse error at line 1, column 5:
// <detail>" or "[json.exception.out_of_range.406] <detail>"; keep the detail, capped so the
// message stays one short line.
std::string parseDetail(const char* message, bool hasPosition) {
    std::string s = message;
    const std::size_t tag = s.find("] ");
    if (tag != std::string::npos) s = s.substr(tag + 2);
    const std::size_t colon = hasPosition ? s.find(": ") : std::string::npos;
    if (colon != std::string::npos) s = s.substr(colon + 2);
    return s.size() > 120 ? s.substr(0, 117) + "..." : s;
}

}  // namespace

TransferFunction parseTransferFunction(const std::string& json, const std::string& what) {
    Json doc;
    try {
        doc = Json::parse(json);
    } catch (const Json::parse_error& e) {
        fail(what, "not valid JSON (byte " + std::to_string(e.byte) + ": " +
                       parseDetail(e.what(), true) + ")");
    } catch (const Json::exception& e) {
        fail(what, "not valid JSON (" + jsonErrorMessage(e.what()) + ")");
    }
    const Json* preset = &doc;
    if (doc.is_array()) {
        if (doc.empty()) fail(what, "not a colour-map preset: the preset array is empty");
        preset = &doc.front();  // documented: only the first preset of a list is read
    }
    if (!preset->is_object())
        fail(what, "not a colour-map preset: expected a JSON array of preset objects");
    TransferFunction tf = readPreset(*preset, what);
    validate(tf, what);
    return tf;
}

TransferFunction loadTransferFunction(const std::filesystem::path& path) {
    return parseTransferFunction(readFile(path), path.string());
}

std::string serializeTransferFunction(const TransferFunction& tf) {
    Json preset = std::visit(
        [](const auto& t) {
            if constexpr (std::is_same_v<std::decay_t<decltype(t)>, TransferFunction2D>)
                return write2D(t);
            else
                return write1D(t);
        },
        tf);
    return Json::array({std::move(preset)}).dump(4) + "\n";
}

void saveTransferFunction(const std::filesystem::path& path, const TransferFunction& tf) {
    validate(tf, path.string());
    writeFileAtomic(path, serializeTransferFunction(tf));
}

}  // namespace tfs
