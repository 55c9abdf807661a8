// `tfstudio-cli render VOLUME [--tf TF.json | --preset NAME] [camera] [--size 256|WxH]
// [--crop ...] [--clip ...] [--cap] [--orientation-marker] [--scale-bar] [--burn-in FIELDS]
// -o OUT.png`.
#include <chrono>
#include <cstdio>
#include <optional>

#include "annotation_flags.h"
#include "cli_common.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/render/ray_cache.h"
#include "tfs/tf/presets.h"
#include "tfs/tf/tf_io.h"

namespace tfs::cli {
namespace {

struct RenderArgs {
    std::string volume, tf, preset, output, size = "512", background = "0,0,0", crop;
    std::vector<std::string> clips;
    bool cached = false, noShading = false, cap = false;
    double samples = 2.0;
    int threads = 0;
    VolumeOptions volumeOptions;
    CameraOptions camera;
    AnnotationFlags overlays;
};

void run(const RenderArgs& a) {
    const auto [w, h] = parseSize(a.size);
    RenderSettings settings;
    settings.width = w;
    settings.height = h;
    settings.samplesPerVoxel = a.samples;
    settings.threads = a.threads;
    settings.background = parseColor(a.background);
    settings.shading.enabled = !a.noShading;
    settings.clipping = parseClipping(a.crop, a.clips, a.cap);
    a.camera.check();
    a.overlays.check();
    if (!a.tf.empty() && !a.preset.empty()) throw InputError("give --tf or --preset, not both");
    if (!a.preset.empty()) flagged("--preset", [&] { (void)makePreset(a.preset, Volume{}); });
    // Read everything and check the output folder before the (long) render.
    TransferFunction tf = a.tf.empty() ? TransferFunction{} : loadTransferFunction(a.tf);
    checkWritable(a.output);
    Volume volume = a.volumeOptions.load(a.volume);
    validateClipping(settings.clipping, volume);
    const Annotations overlays = a.overlays.annotations(a.volume, a.volumeOptions.series);
    std::optional<text::Font> font;  // before the render: a missing font must not cost one
    if (overlays.any()) font.emplace(annotationFontHeight(w, h));
    if (a.tf.empty()) {
        const std::string name = a.preset.empty() ? defaultPresetName(volume) : a.preset;
        if (a.preset.empty())
            std::fprintf(stderr, "tfstudio-cli: note: no --tf given: preset %s\n", name.c_str());
        tf = makePreset(name, volume);
    }
    const Camera camera = a.camera.get(volume);
    const auto start = std::chrono::steady_clock::now();
    const PreparedVolume prepared(std::move(volume));  // one copy of the voxels, not two
    Image image;
    if (a.cached) {
        const RayCache cache(prepared, camera, settings, prepared.lutDomain(settings, is2D(tf)));
        image = cache.render(tf);
    } else {
        image = render(prepared, tf, camera, settings);
    }
    if (overlays.any()) {
        AnnotationFlags::printNotices(prepared.volume(), {camera}, overlays);
        drawAnnotations(image, prepared.volume(), camera, overlays, *font);
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    writePng(a.output, image);
    std::printf("wrote %s (%dx%d, %.0f ms)\n", a.output.c_str(), w, h, ms);
}

}  // namespace

void addRenderCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* sub = app.add_subcommand("render", "Render a volume with a transfer function to PNG");
    sub->add_option("volume", args->volume, "Volume file or DICOM folder")->required();
    sub->add_option("--tf", args->tf,
                    "Transfer function (ParaView preset JSON); without it and --preset, the "
                    "volume's default preset (ct-bone for CT, mr-skin otherwise)");
    sub->add_option("--preset", args->preset,
                    "A built-in preset instead of --tf (see `tfstudio-cli preset --list`)");
    sub->add_option("-o,--output", args->output, "Output PNG")->required();
    sub->add_option("--size", args->size,
                    "Image size: N, WxH or 1080p, 720p, square-1080, 4k (default 512)");
    sub->add_option("--background", args->background, "Background r,g,b in 0..1 or #rrggbb");
    sub->add_option("--samples-per-voxel", args->samples, "Ray samples per voxel (default 2)");
    addThreadsOption(*sub, args->threads);
    sub->add_flag("--cached", args->cached,
                  "Use the cached fast path (same image within tolerance)");
    sub->add_flag("--no-shading", args->noShading, "Turn gradient shading off");
    sub->add_option("--crop", args->crop, "Crop box x0,x1,y0,y1,z0,z1 (world mm)");
    sub->add_option("--clip", args->clips,
                    "Clip plane nx,ny,nz,d keeping n.x >= d (world mm); repeat for up to 6")
        ->allow_extra_args(false);
    sub->add_flag("--cap", args->cap, "Shade the cut surfaces with the cut's normal");
    args->camera.add(*sub);
    args->volumeOptions.add(*sub);
    args->overlays.add(*sub);
    sub->callback([args] { run(*args); });
}

}  // namespace tfs::cli
