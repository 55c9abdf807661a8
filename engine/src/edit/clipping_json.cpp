// Clipping as JSON: the object edit specs and animation projects share.
#include "tfs/edit/clipping_json.h"

#include <nlohmann/json.hpp>

#include "tfs/core/error.h"

namespace tfs {

using nlohmann::json;

Clipping parseClipping(const std::string& text, const std::string& what) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw InputError(what, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) throw InputError(what, "must be an object with crop, planes and cap");
    for (const auto& [k, v] : j.items())
        if (k != "crop" && k != "planes" && k != "cap")
            throw InputError(what, "unknown key '" + k + "' (expected crop, planes, cap)");
    auto number = [&](const json& v, const std::string& field) {
        if (!v.is_number()) throw InputError(what, field + ": must be numbers");
        return v.get<double>();
    };
    std::optional<std::array<double, 6>> crop;
    if (j.contains("crop")) {
        const json& c = j["crop"];
        if (!c.is_array() || c.size() != 6)
            throw InputError(what, "crop: must be [x0, x1, y0, y1, z0, z1] (mm)");
        std::array<double, 6> b{};
        for (int q = 0; q < 6; ++q) b[q] = number(c[q], "crop");
        crop = b;
    }
    std::vector<std::array<double, 4>> planes;
    if (j.contains("planes")) {
        const json& p = j["planes"];
        if (!p.is_array()) throw InputError(what, "planes: must be an array of [nx, ny, nz, d]");
        for (std::size_t i = 0; i < p.size(); ++i) {
            const std::string field = "planes[" + std::to_string(i) + "]";
            if (!p[i].is_array() || p[i].size() != 4)
                throw InputError(what, field + ": must be [nx, ny, nz, d]");
            planes.push_back({number(p[i][0], field), number(p[i][1], field),
                              number(p[i][2], field), number(p[i][3], field)});
        }
    }
    bool cap = false;
    if (j.contains("cap")) {
        if (!j["cap"].is_boolean()) throw InputError(what, "cap: must be true or false");
        cap = j["cap"].get<bool>();
    }
    return makeClipping(crop, planes, cap, what);
}

std::string serializeClipping(const Clipping& c) {
    json j = json::object();
    if (c.box) j["crop"] = c.box->bounds;
    if (!c.planes.empty()) {
        json planes = json::array();
        for (const ClipPlane& p : c.planes)
            planes.push_back({p.normal[0], p.normal[1], p.normal[2], p.d});
        j["planes"] = planes;
    }
    if (c.cap) j["cap"] = true;
    return j.dump();
}

}  // namespace tfs
