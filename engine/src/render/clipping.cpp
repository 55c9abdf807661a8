// Clipping a ray's interval against a crop box and half-space planes.
#include "tfs/render/clipping.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "tfs/core/error.h"

namespace tfs {
namespace {

std::string mm(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

bool finite3(const std::array<double, 3>& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// Raises t0 to `t` (recording the cut's normal) when it is later than the current entry.
void raiseEntry(double t, const std::array<double, 3>& normal, double& t0, bool& cut,
                std::array<double, 3>* entryNormal) {
    if (t > t0) {
        t0 = t;
        cut = true;
        if (entryNormal) *entryNormal = normal;
    }
}

}  // namespace

ClipPlane makePlane(const std::array<double, 3>& normal, double d, const std::string& what) {
    if (!finite3(normal) || !std::isfinite(d))
        throw InputError(what, "plane normal and d must be finite numbers");
    const double len =
        std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    if (!(len > 1e-12)) throw InputError(what, "plane normal must not be zero");
    return {{normal[0] / len, normal[1] / len, normal[2] / len}, d / len};
}

Clipping makeClipping(const std::optional<std::array<double, 6>>& crop,
                      const std::vector<std::array<double, 4>>& planes, bool cap,
                      const std::string& what) {
    if (planes.size() > std::size_t(kMaxClipPlanes))
        throw InputError(what, "at most " + std::to_string(kMaxClipPlanes) + " clip planes, got " +
                                   std::to_string(planes.size()));
    Clipping c;
    c.cap = cap;
    for (std::size_t i = 0; i < planes.size(); ++i) {
        const auto& p = planes[i];
        c.planes.push_back(
            makePlane({p[0], p[1], p[2]}, p[3], what + ": clip plane " + std::to_string(i + 1)));
    }
    if (crop) {
        static const char* axis[3] = {"x", "y", "z"};
        for (int q = 0; q < 3; ++q) {
            const double lo = (*crop)[2 * q], hi = (*crop)[2 * q + 1];
            if (!std::isfinite(lo) || !std::isfinite(hi))
                throw InputError(what, "crop box bounds must be finite numbers");
            if (!(lo < hi))
                throw InputError(what,
                                 std::string("crop box is inverted or empty along ") + axis[q]);
        }
        c.box = CropBox{*crop};
    }
    return c;
}

void validate(const Clipping& c, const Volume& volume, const std::string& what) {
    if (c.planes.size() > std::size_t(kMaxClipPlanes))
        throw InputError(what, "at most " + std::to_string(kMaxClipPlanes) + " clip planes, got " +
                                   std::to_string(c.planes.size()));
    for (std::size_t i = 0; i < c.planes.size(); ++i) {
        const ClipPlane& p = c.planes[i];
        const std::string name = "clip plane " + std::to_string(i + 1);
        if (!finite3(p.normal) || !std::isfinite(p.d))
            throw InputError(what, name + ": normal and d must be finite numbers");
        const double len = std::sqrt(p.normal[0] * p.normal[0] + p.normal[1] * p.normal[1] +
                                     p.normal[2] * p.normal[2]);
        if (std::fabs(len - 1.0) > 1e-6)
            throw InputError(what, name + ": normal must be a unit vector");
    }
    if (!c.box) return;
    const auto& b = c.box->bounds;
    const auto e = volume.extent();
    static const char* axis[3] = {"x", "y", "z"};
    for (int q = 0; q < 3; ++q) {
        const double lo = b[2 * q], hi = b[2 * q + 1];
        if (!std::isfinite(lo) || !std::isfinite(hi))
            throw InputError(what, "crop box bounds must be finite numbers");
        if (!(lo < hi))
            throw InputError(what, std::string("crop box is inverted or empty along ") + axis[q] +
                                       " (" + std::to_string(lo) + " >= " + std::to_string(hi) +
                                       ")");
        const double vlo = volume.origin[q], vhi = volume.origin[q] + e[q];
        if (hi <= vlo || lo >= vhi)
            throw InputError(what, std::string("crop box lies outside the volume along ") +
                                       axis[q] + " (volume " + mm(vlo) + " .. " + mm(vhi) + " mm)");
    }
}

bool clipInterval(const Clipping& c, const std::array<double, 3>& o, const std::array<double, 3>& d,
                  double& t0, double& t1, bool& cut, std::array<double, 3>* entryNormal) {
    cut = false;
    if (c.box) {
        const auto& b = c.box->bounds;
        for (int q = 0; q < 3; ++q) {
            const double lo = b[2 * q], hi = b[2 * q + 1];
            if (std::fabs(d[q]) < 1e-12) {
                if (o[q] < lo || o[q] > hi) return false;
                continue;
            }
            double a = (lo - o[q]) / d[q], z = (hi - o[q]) / d[q];
            if (a > z) std::swap(a, z);
            std::array<double, 3> n{0, 0, 0};
            n[q] = d[q] > 0 ? 1.0 : -1.0;  // the face the ray enters through, facing inwards
            raiseEntry(a, n, t0, cut, entryNormal);
            t1 = std::min(t1, z);
        }
    }
    for (const ClipPlane& p : c.planes) {
        const double nd = p.normal[0] * d[0] + p.normal[1] * d[1] + p.normal[2] * d[2];
        const double no = p.normal[0] * o[0] + p.normal[1] * o[1] + p.normal[2] * o[2];
        if (std::fabs(nd) < 1e-12) {
            if (no < p.d) return false;
            continue;
        }
        const double t = (p.d - no) / nd;
        if (nd > 0)
            raiseEntry(t, p.normal, t0, cut, entryNormal);
        else
            t1 = std::min(t1, t);
    }
    return t1 > t0;
}

bool keeps(const Clipping& c, const std::array<double, 3>& x) {
    if (c.box) {
        const auto& b = c.box->bounds;
        for (int q = 0; q < 3; ++q)
            if (x[q] < b[2 * q] || x[q] > b[2 * q + 1]) return false;
    }
    for (const ClipPlane& p : c.planes)
        if (p.normal[0] * x[0] + p.normal[1] * x[1] + p.normal[2] * x[2] < p.d) return false;
    return true;
}

Clipping lerp(const Clipping& a, const Clipping& b, double t) {
    if (a.box.has_value() != b.box.has_value() || a.planes.size() != b.planes.size())
        throw InputError(
            "clipping keys must have the same shape (both or neither with a crop box, "
            "the same number of planes) to be interpolated");
    Clipping out;
    out.cap = a.cap;
    if (a.box) {
        CropBox box;
        for (int q = 0; q < 6; ++q)
            box.bounds[q] = (1 - t) * a.box->bounds[q] + t * b.box->bounds[q];
        out.box = box;
    }
    for (std::size_t i = 0; i < a.planes.size(); ++i) {
        std::array<double, 3> n;
        for (int q = 0; q < 3; ++q)
            n[q] = (1 - t) * a.planes[i].normal[q] + t * b.planes[i].normal[q];
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(len > 1e-9))
            throw InputError("clip plane " + std::to_string(i + 1) +
                             ": opposite normals cannot be interpolated");
        out.planes.push_back(
            {{n[0] / len, n[1] / len, n[2] / len}, (1 - t) * a.planes[i].d + t * b.planes[i].d});
    }
    return out;
}

std::string clippingText(const Clipping& c) {
    if (!c.active()) return {};
    std::ostringstream k;
    k.precision(17);
    k << "clip";
    if (c.box)
        for (double v : c.box->bounds) k << ',' << v;
    for (const ClipPlane& p : c.planes)
        k << ";" << p.normal[0] << ',' << p.normal[1] << ',' << p.normal[2] << ',' << p.d;
    k << (c.cap ? ";cap" : "");
    return k.str();
}

}  // namespace tfs
