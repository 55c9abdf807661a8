// Camera, clipping and caption tracks: keys on a time axis, sampled per frame.
#include "tfs/timeline/tracks.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "tfs/core/error.h"
#include "tfs/core/vec3.h"
#include "tfs/timeline/interpolate.h"
#include "tfs/timeline/project.h"

namespace tfs::timeline {
namespace {

using Vec = Vec3;

Vec unitAxis(const Vec& axis) {
    const double len = length(axis);
    if (!std::isfinite(len) || !(len > 1e-12))
        throw InputError("turntable axis must be a non-zero vector of finite numbers");
    return {axis[0] / len, axis[1] / len, axis[2] / len};
}

std::string seconds(double t) {
    std::ostringstream o;
    o << t;
    return o.str();
}

constexpr double kDeg = 180.0 / std::numbers::pi;

// The stretch [keys[k], keys[k+1]] holding t and the eased position in it; k = -1 before
// the first key, k = size-1 after the last.
template <class Key>
std::pair<int, double> locate(const std::vector<Key>& keys, double t) {
    if (keys.empty() || t <= keys.front().time) return {keys.empty() ? -1 : 0, 0.0};
    for (std::size_t k = 0; k + 1 < keys.size(); ++k)
        if (t < keys[k + 1].time) {
            const double u = (t - keys[k].time) / (keys[k + 1].time - keys[k].time);
            return {static_cast<int>(k), ease(keys[k].easing, u)};
        }
    return {static_cast<int>(keys.size()) - 1, 0.0};
}

}  // namespace

Camera rotateCamera(const Camera& camera, const Vec& axisIn, double degrees) {
    const Vec axis = unitAxis(axisIn);
    const CameraFrame f = makeFrame(camera, {0, 0, 0}, 1.0);
    const Vec toEye = rotate({-f.direction[0], -f.direction[1], -f.direction[2]}, axis, degrees);
    const Vec up = rotate(f.up, axis, degrees);
    // makeFrame: toEye = (sin az cos el, sin el, cos az cos el); up before the roll is
    // (-sin az sin el, cos el, -cos az sin el); the roll turns it by -roll about the view
    // direction.
    Camera c = camera;
    const double el = std::asin(std::clamp(toEye[1], -1.0, 1.0));
    const double az = std::hypot(toEye[0], toEye[2]) > 1e-12 ? std::atan2(toEye[0], toEye[2])
                                                             : 0.0;  // straight up or down
    const Vec u0{-std::sin(az) * std::sin(el), std::cos(el), -std::cos(az) * std::sin(el)};
    const Vec dir{-toEye[0], -toEye[1], -toEye[2]};
    const double turn = std::atan2(dot(cross(u0, up), dir), dot(u0, up));
    c.azimuth = az * kDeg;
    c.elevation = el * kDeg;
    c.roll = -turn * kDeg;
    return c;
}

std::vector<CameraKey> turntable(const Camera& start, const Vec& axis, double t0, double t1,
                                 double degrees) {
    if (!(t1 > t0)) throw InputError("turntable: the end time must come after the start");
    if (!std::isfinite(degrees)) throw InputError("turntable: degrees must be finite");
    CameraKey a, b;
    a.time = t0;
    a.camera = start;
    a.easing = Easing::Linear;
    a.turntable = Turntable{unitAxis(axis), degrees};
    b.time = t1;
    b.camera = rotateCamera(start, a.turntable->axis, degrees);
    b.easing = Easing::Linear;
    return {a, b};
}

std::vector<CameraKey> orbit(const Camera& a, const Camera& b, double t0, double t1,
                             Easing easing) {
    if (!(t1 > t0)) throw InputError("orbit: the end time must come after the start");
    CameraKey ka, kb;
    ka.time = t0;
    ka.camera = a;
    ka.easing = easing;
    kb.time = t1;
    kb.camera = b;
    kb.easing = easing;
    return {ka, kb};
}

Camera cameraAt(const std::vector<CameraKey>& keys, double t) {
    if (keys.empty()) throw Error("cameraAt: an empty camera track");
    const auto [k, a] = locate(keys, t);
    const CameraKey& key = keys[static_cast<std::size_t>(k)];
    if (static_cast<std::size_t>(k) + 1 >= keys.size() || a == 0.0) return key.camera;
    const CameraKey& next = keys[static_cast<std::size_t>(k) + 1];
    if (key.turntable) {
        Camera c = rotateCamera(key.camera, key.turntable->axis, key.turntable->degrees * a);
        c.zoom = key.camera.zoom * std::pow(next.camera.zoom / key.camera.zoom, a);
        return c;
    }
    return lerp(key.camera, next.camera, a);
}

Clipping clippingAt(const std::vector<ClippingKey>& keys, double t) {
    if (keys.empty()) return {};
    const auto [k, a] = locate(keys, t);
    const ClippingKey& key = keys[static_cast<std::size_t>(k)];
    if (static_cast<std::size_t>(k) + 1 >= keys.size() || a == 0.0) return key.clipping;
    return lerp(key.clipping, keys[static_cast<std::size_t>(k) + 1].clipping, a);
}

std::pair<std::string, double> captionAt(const std::vector<CaptionKey>& keys, double t) {
    constexpr double kFade = 0.25;
    for (auto it = keys.rbegin(); it != keys.rend(); ++it) {
        if (t < it->time || t >= it->time + it->duration) continue;
        const double fade = std::min(kFade, it->duration / 2);
        const double in = (t - it->time) / fade, out = (it->time + it->duration - t) / fade;
        return {it->text, std::clamp(std::min(in, out), 0.0, 1.0)};
    }
    return {"", 0.0};
}

void validate(const Tracks& tracks, double end, const std::string& what) {
    auto times = [&](const auto& keys, const std::string& track) {
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const std::string field = "tracks." + track + "[" + std::to_string(i) + "].time";
            const double t = keys[i].time;
            if (!std::isfinite(t) || t < 0 || t > end + 1e-9)
                throw InputError(what, field + ": " + seconds(t) +
                                           " s lies outside the animation (0 .. " + seconds(end) +
                                           " s)");
            if (i > 0 && !(t > keys[i - 1].time))
                throw InputError(what,
                                 field + ": " +
                                     (t == keys[i - 1].time ? "two keys at one time on one track"
                                                            : "keys must be in time order"));
        }
    };
    times(tracks.camera, "camera");
    times(tracks.clipping, "clipping");
    times(tracks.captions, "captions");
    for (std::size_t i = 0; i < tracks.camera.size(); ++i)
        if (tracks.camera[i].turntable) {
            try {
                (void)unitAxis(tracks.camera[i].turntable->axis);
            } catch (const InputError& e) {
                throw InputError(what, "tracks.camera[" + std::to_string(i) + "]: " + e.what());
            }
        }
    for (std::size_t i = 1; i < tracks.clipping.size(); ++i) {
        try {
            (void)lerp(tracks.clipping[i - 1].clipping, tracks.clipping[i].clipping, 0.5);
        } catch (const InputError& e) {
            throw InputError(what, "tracks.clipping[" + std::to_string(i) + "]: " + e.what());
        }
    }
    for (std::size_t i = 0; i < tracks.captions.size(); ++i)
        if (!(tracks.captions[i].duration > 0) || !std::isfinite(tracks.captions[i].duration))
            throw InputError(
                what, "tracks.captions[" + std::to_string(i) + "].duration: must be > 0 seconds");
}

}  // namespace tfs::timeline
