#include "cli_common.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/core/frame_sizes.h"

namespace tfs::cli {
namespace {

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, sep);) parts.push_back(p);
    return parts;
}

double toNumber(const std::string& text, const std::string& what) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size()) return v;
    } catch (const std::exception&) {
    }
    throw InputError(what + ": '" + text + "' is not a number");
}

}  // namespace

std::pair<int, int> parseRange(const std::string& text, const std::string& flag) {
    auto index = [&](const std::string& part) {
        if (part.empty() || part.size() > 9 ||
            part.find_first_not_of("0123456789") != std::string::npos)
            throw InputError(flag, "'" + text + "' is not a range A-B of indices from 0");
        return std::stoi(part);
    };
    const std::size_t dash = text.find('-');
    const int first = index(text.substr(0, dash));
    const int last = dash == std::string::npos ? first : index(text.substr(dash + 1));
    if (last < first) throw InputError(flag, "'" + text + "' ends before it starts");
    return {first, last};
}

void prepareCacheFolder(const std::filesystem::path& folder, const std::string& flag) {
    std::error_code ec;
    if (std::filesystem::exists(folder, ec) && !std::filesystem::is_directory(folder, ec))
        throw InputError(flag, folder.string() + " exists and is not a folder");
    std::filesystem::create_directories(folder, ec);
    if (ec)
        throw InputError(
            flag, "cannot create the cache folder " + folder.string() + " (" + ec.message() + ")");
    flagged(flag, [&] { checkWritable(folder / ".tfs-probe"); });
}

void RawOptions::add(CLI::App& app) {
    app.add_option("--raw-dims", dims, "Read the file as headerless raw data of size X,Y,Z");
    app.add_option("--raw-type", type, "Raw voxel type: uint8, int16, uint16, float32, ...");
    app.add_option("--raw-endian", endian, "Raw byte order: little or big");
    app.add_option("--raw-spacing", spacing, "Raw voxel spacing in mm: X,Y,Z");
    app.add_option("--raw-header", header, "Bytes to skip at the start of the raw file");
}

std::optional<RawLayout> RawOptions::layout() const {
    if (dims.empty()) return std::nullopt;
    RawLayout l;
    const auto d = split(dims, ',');
    const auto s = split(spacing, ',');
    if (d.size() != 3) throw InputError("--raw-dims needs X,Y,Z, got '" + dims + "'");
    if (s.size() != 3) throw InputError("--raw-spacing needs X,Y,Z, got '" + spacing + "'");
    for (int q = 0; q < 3; ++q) {
        const double v = toNumber(d[q], "--raw-dims");
        if (v < 1 || v != static_cast<int>(v))
            throw InputError("--raw-dims: each size must be a positive whole number");
        l.dims[q] = static_cast<int>(v);
        l.spacing[q] = toNumber(s[q], "--raw-spacing");
        if (!(l.spacing[q] > 0)) throw InputError("--raw-spacing: each value must be positive");
    }
    flagged("--raw-type", [&] { l.type = parseScalarType(type); });
    if (endian != "little" && endian != "big")
        throw InputError("--raw-endian must be 'little' or 'big', got '" + endian + "'");
    l.bigEndian = endian == "big";
    l.headerBytes = header;
    return l;
}

void VolumeOptions::add(CLI::App& app) {
    raw.add(app);
    app.add_option("--series", series,
                   "DICOM: the series to read, its UID or number in `info` (default the largest)");
}

Volume VolumeOptions::load(const std::string& path) const {
    LoadOptions options;
    options.raw = raw.layout();
    options.series = series;
    Volume volume = loadVolume(path, options);
    printNotices(volume);
    return volume;
}

void printNotices(const std::vector<std::string>& notices) {
    for (const auto& n : notices) std::fprintf(stderr, "tfstudio-cli: note: %s\n", n.c_str());
}

void printNotices(const Volume& volume) { printNotices(volume.notices); }

void CameraOptions::add(CLI::App& app) {
    angles_.push_back(app.add_option("--azimuth", camera.azimuth,
                                     "Degrees about the view-up axis (VTK convention)"));
    angles_.push_back(
        app.add_option("--elevation", camera.elevation, "Degrees about the camera's right axis"));
    angles_.push_back(app.add_option("--roll", camera.roll, "Degrees about the view direction"));
    app.add_option("--view", view,
                   "A standard view from the patient frame: anterior, posterior, left, right, "
                   "superior or inferior (head up; overrides the angles)");
    app.add_option("--zoom", camera.zoom, "Magnification; 1 fits the volume");
    app.add_flag("--perspective", perspective, "Perspective instead of orthographic projection");
    app.add_option("--view-angle", camera.viewAngle, "Perspective view angle in degrees");
}

Camera CameraOptions::get() const {
    Camera c = camera;
    c.projection = perspective ? Projection::Perspective : Projection::Orthographic;
    return c;
}

void CameraOptions::check() const {
    if (!view.empty()) flagged("--view", [&] { (void)parseNamedView(view); });
}

Camera CameraOptions::get(const Volume& volume) const {
    check();
    const Camera base = get();
    bool anglesGiven = false;
    for (const CLI::Option* o : angles_) anglesGiven = anglesGiven || o->count() > 0;
    if (view.empty() && (anglesGiven || !volume.orientationKnown)) return base;
    if (const std::string notice = viewFrameNotice(volume); !notice.empty())
        std::fprintf(stderr, "tfstudio-cli: note: %s\n", notice.c_str());
    return viewCamera(volume, view.empty() ? NamedView::Anterior : parseNamedView(view), base);
}

std::pair<int, int> parseSize(const std::string& text) {
    if (const auto named = findFrameSize(text)) return {named->width, named->height};
    const auto x = text.find('x');
    const std::string expected =
        "--size: '" + text + "' must be N or WxH (1 <= N <= 16384) or one of " + frameSizeNames();
    auto whole = [&](const std::string& part) {
        if (part.empty()) throw InputError(expected);
        double v = 0;
        try {
            v = toNumber(part, "--size");
        } catch (const InputError&) {
            throw InputError(expected);
        }
        if (v < 1 || v > 16384 || v != static_cast<int>(v)) throw InputError(expected);
        return static_cast<int>(v);
    };
    if (x == std::string::npos) {
        const int n = whole(text);
        return {n, n};
    }
    return {whole(text.substr(0, x)), whole(text.substr(x + 1))};
}

Rgb parseColor(const std::string& text) {
    if (!text.empty() && text[0] == '#' && text.size() == 7) {
        Rgb c;
        for (int q = 0; q < 3; ++q) {
            try {
                c[q] = std::stoi(text.substr(1 + 2 * q, 2), nullptr, 16) / 255.0f;
            } catch (const std::exception&) {
                throw InputError("--background: '" + text + "' is not a #rrggbb colour");
            }
        }
        return c;
    }
    const auto parts = split(text, ',');
    if (parts.size() != 3) throw InputError("--background needs r,g,b (0..1) or #rrggbb");
    Rgb c;
    for (int q = 0; q < 3; ++q) {
        c[q] = static_cast<float>(toNumber(parts[q], "--background"));
        if (c[q] < 0 || c[q] > 1) throw InputError("--background: components must lie in 0..1");
    }
    return c;
}

static std::vector<double> numbers(const std::string& text, std::size_t count,
                                   const std::string& flag, const std::string& form) {
    const auto parts = split(text, ',');
    if (parts.size() != count)
        throw InputError(flag + ": '" + text + "' must be " + form + " (" + std::to_string(count) +
                         " numbers)");
    std::vector<double> v;
    for (const auto& p : parts) {
        const double x = toNumber(p, flag);
        if (!std::isfinite(x))
            throw InputError(flag + ": '" + text + "' holds a non-finite number");
        v.push_back(x);
    }
    return v;
}

Clipping parseClipping(const std::string& crop, const std::vector<std::string>& clips, bool cap) {
    std::optional<std::array<double, 6>> box;
    if (!crop.empty()) {
        const auto v = numbers(crop, 6, "--crop", "x0,x1,y0,y1,z0,z1 in mm");
        box = std::array<double, 6>{v[0], v[1], v[2], v[3], v[4], v[5]};
        flagged("--crop", [&] { (void)makeClipping(box, {}, cap, ""); });
    }
    if (clips.size() > std::size_t(kMaxClipPlanes))
        throw InputError("--clip: at most " + std::to_string(kMaxClipPlanes) + " planes, got " +
                         std::to_string(clips.size()));
    std::vector<std::array<double, 4>> planes;
    for (const auto& c : clips) {
        const auto v = numbers(c, 4, "--clip", "nx,ny,nz,d");
        planes.push_back({v[0], v[1], v[2], v[3]});
        flagged("--clip '" + c + "'", [&] { (void)makePlane({v[0], v[1], v[2]}, v[3], ""); });
    }
    return makeClipping(box, planes, cap, "--clip");
}

void validateClipping(const Clipping& clipping, const Volume& volume) {
    validate(clipping, volume, "--crop");
}

}  // namespace tfs::cli
