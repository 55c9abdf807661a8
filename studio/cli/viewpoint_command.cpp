// `tfstudio-cli viewpoint VOLUME --tf TF.json [--candidates 64] [--crop ...] [--clip ...]
// [--json] [--sheet SHEET.png]`: the best camera by viewpoint entropy, for the whole TF or for
// features selected on views, of what the clipping keeps.
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "tfs/core/error.h"
#include "tfs/selection/viewpoint.h"
#include "tfs/tf/tf_io.h"

namespace tfs::cli {
namespace {

struct ViewpointArgs {
    std::string volume, tf, sheet, crop;
    std::vector<std::string> features, clips;
    bool cap = false;
    int candidates = 64, grid = 48, sheetCount = 0, tile = 128, columns = 8, threads = 0;
    int show = 5;
    double zoom = 1.0, samples = 2.0;
    bool json = false;
    VolumeOptions volumeOptions;
};

/// "MASK.png@azimuth,elevation" -> a feature selected in that view (zoom as --zoom).
SelectedFeature parseFeature(const std::string& text, double zoom) {
    const auto at = text.rfind('@');
    if (at == std::string::npos)
        throw InputError("--feature: expected MASK.png@azimuth,elevation, got '" + text + "'");
    const std::string path = text.substr(0, at), angles = text.substr(at + 1);
    const auto comma = angles.find(',');
    SelectedFeature f;
    try {
        std::size_t used1 = 0, used2 = 0;
        f.camera.azimuth = std::stod(angles.substr(0, comma), &used1);
        f.camera.elevation = std::stod(angles.substr(comma + 1), &used2);
        if (comma == std::string::npos || used1 != comma || used2 != angles.size() - comma - 1)
            throw std::invalid_argument("angles");
    } catch (const std::exception&) {
        throw InputError("--feature: '" + angles + "' is not azimuth,elevation in degrees");
    }
    f.camera.zoom = zoom;
    f.mask = readMaskPng(path);
    if (f.mask.count() == 0) throw InputError(path, "the feature mask selects no pixels");
    return f;
}

nlohmann::json toJson(const ViewScore& v) {
    // "view": the patient-frame angles a person reads; "camera": what render takes.
    return {{"view", {{"azimuth", v.view.azimuth}, {"elevation", v.view.elevation}}},
            {"camera",
             {{"azimuth", v.camera.azimuth},
              {"elevation", v.camera.elevation},
              {"roll", v.camera.roll}}},
            {"score", v.score}};
}

void run(const ViewpointArgs& a) {
    if (a.show < 0) throw InputError("--show must be 0 or more");
    const TransferFunction tf = loadTransferFunction(a.tf);
    std::vector<SelectedFeature> features;
    for (const auto& f : a.features) features.push_back(parseFeature(f, a.zoom));
    const Clipping clipping = parseClipping(a.crop, a.clips, a.cap);
    const Volume volume = a.volumeOptions.load(a.volume);
    validateClipping(clipping, volume);
    const auto since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    auto start = std::chrono::steady_clock::now();
    const PreparedVolume prepared(volume);
    const double prepareSeconds = since(start);
    start = std::chrono::steady_clock::now();
    ViewpointOptions options;
    options.candidates = a.candidates;
    options.gridSize = a.grid;
    options.zoom = a.zoom;
    options.settings.threads = a.threads;
    options.settings.samplesPerVoxel = a.samples;
    options.settings.clipping = clipping;
    const Lut lut = buildLut(tf, prepared.lutDomain(options.settings, is2D(tf)));
    const ViewpointResult result = features.empty()
                                       ? findBestViewpoint(prepared, lut, options)
                                       : findBestViewpoint(prepared, lut, features, options);
    const double seconds = since(start);
    if (!a.sheet.empty()) {
        const int count = a.sheetCount > 0 ? a.sheetCount : static_cast<int>(result.ranked.size());
        writePng(a.sheet,
                 viewpointSheet(prepared, lut, result, count, a.tile, a.columns, options.settings));
    }
    const ViewScore& best = result.best();
    if (a.json) {
        nlohmann::json ranked = nlohmann::json::array();
        for (const auto& v : result.ranked) ranked.push_back(toJson(v));
        nlohmann::json j = toJson(best);
        j["candidates"] = ranked;
        j["features"] = features.size();
        j["seconds"] = seconds;
        j["prepare_seconds"] = prepareSeconds;
        if (!a.sheet.empty()) j["sheet"] = a.sheet;
        std::printf("%s\n", j.dump(2).c_str());
        return;
    }
    const auto line = [](const ViewScore& v) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "view azimuth %.1f elevation %.1f score %.4f (render --azimuth %.1f "
                      "--elevation %.1f --roll %.1f)",
                      v.view.azimuth, v.view.elevation, v.score, v.camera.azimuth,
                      v.camera.elevation, v.camera.roll);
        return std::string(text);
    };
    std::printf("%s\n", line(best).c_str());
    const int show = std::min<int>(a.show, static_cast<int>(result.ranked.size()));
    for (int i = 1; i < show; ++i) std::printf("  #%d %s\n", i + 1, line(result.ranked[i]).c_str());
    std::printf("(%zu candidates ranked in %.2f s after %.2f s preparing the volume%s%s)\n",
                result.ranked.size(), seconds, prepareSeconds,
                a.sheet.empty() ? "" : "; contact sheet ", a.sheet.c_str());
}

}  // namespace

void addViewpointCommand(CLI::App& app) {
    auto a = std::make_shared<ViewpointArgs>();
    CLI::App* sub = app.add_subcommand(
        "viewpoint", "Find a good camera by viewpoint entropy over candidate views");
    sub->add_option("volume", a->volume, "Volume file or DICOM folder")->required();
    sub->add_option("--tf", a->tf, "Transfer function (ParaView preset JSON)")->required();
    sub->add_option("--candidates", a->candidates, "Views on the sphere (default 64)");
    sub->add_option("--grid", a->grid, "Coarse grid voxels along the longest axis (default 48)");
    sub->add_option("--feature", a->features,
                    "Only rank for a feature: MASK.png@azimuth,elevation (repeatable)")
        ->allow_extra_args(false);
    sub->add_option("--zoom", a->zoom, "Zoom of the cameras returned and rendered (default 1)");
    sub->add_option("--sheet", a->sheet, "Write a contact sheet PNG of the ranked candidates");
    sub->add_option("--sheet-count", a->sheetCount, "Candidates on the sheet (default all)");
    sub->add_option("--tile", a->tile, "Sheet tile size in pixels (default 128)");
    sub->add_option("--columns", a->columns, "Sheet columns (default 8)");
    sub->add_option("--show", a->show, "Ranked views printed (default 5)");
    sub->add_option("--crop", a->crop, "Crop box x0,x1,y0,y1,z0,z1 (world mm)");
    sub->add_option("--clip", a->clips,
                    "Clip plane nx,ny,nz,d keeping n.x >= d (world mm); repeat for up to 6")
        ->allow_extra_args(false);
    sub->add_flag("--cap", a->cap, "Shade the cut surfaces on the sheet with the cut's normal");
    sub->add_option("--samples-per-voxel", a->samples, "Ray samples per voxel for the sheet");
    addThreadsOption(*sub, a->threads);
    sub->add_flag("--json", a->json, "Machine-readable output (every candidate, ranked)");
    a->volumeOptions.add(*sub);
    sub->callback([a] { run(*a); });
}

}  // namespace tfs::cli
