// tfs-bench-render: milliseconds per frame while the TF changes every frame, for the direct
// path, the cached path (RayCache) and VTK's vtkFixedPointVolumeRayCastMapper, with the same
// view, TFs and render settings, in one run. Usage:
//   tfs-bench-render CT.nhdr TFDIR [--frames N] [--size 256] [--out DIR] [--no-skip]
// TFDIR holds ct-skin.json and ct-bone.json; timed frame f renders their blend with weight
// f/(N-1), so the last frame is the bone TF.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "tfs/core/error.h"
#include "tfs/core/image.h"
#include "tfs/core/parallel.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/ray_cache.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/lut.h"
#include "tfs/tf/tf_io.h"
#include "vtk_reference.h"

namespace {

using namespace tfs;
using Clock = std::chrono::steady_clock;

struct Options {
    std::string ct, tfDir, out;
    int frames = 50, size = 256, warmup = 3, threads = 0;
    bool noShading = false;
    bool noSkip = false;
};

// Wall time is what a user waits; process CPU time (all threads) is the work itself, which
// stays meaningful when other jobs share the two cores.
struct Stopwatch {
    Clock::time_point wall = Clock::now();
    std::clock_t cpu = std::clock();
    [[nodiscard]] double wallMs() const {
        return std::chrono::duration<double, std::milli>(Clock::now() - wall).count();
    }
    [[nodiscard]] double cpuMs() const {
        return 1000.0 * double(std::clock() - cpu) / CLOCKS_PER_SEC;
    }
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

struct Timing {
    std::vector<double> wall, cpu;  ///< ms, one entry per timed frame
    void add(double wallMs, double cpuMs) {
        wall.push_back(wallMs);
        cpu.push_back(cpuMs);
    }
    [[nodiscard]] double median() const { return ::median(wall); }
    [[nodiscard]] double mean() const {
        return std::accumulate(wall.begin(), wall.end(), 0.0) / double(wall.size());
    }
    [[nodiscard]] double min() const { return *std::min_element(wall.begin(), wall.end()); }
};

struct Results {
    std::string loadAverage;
    double loadMs = 0, prepareMs = 0, supportMs = 0, cacheMs = 0, vtkFirstMs = 0;
    long long supportCells = 0, domainCells = 0;
    std::size_t cacheSamples = 0, cacheBytes = 0;
    int vtkThreads = 0;
    Timing direct, cached, cachedLut, cachedRender, cachedOneThread, vtk;
    Image directImage, cachedImage, vtkImage;  ///< last frame of each path
};

TransferFunction1D load1D(const std::filesystem::path& path) {
    TransferFunction tf = loadTransferFunction(path);
    if (is2D(tf)) throw InputError(path.string(), "the benchmark needs a 1D TF");
    return std::get<TransferFunction1D>(tf);
}

// Both TFs are piecewise linear, so their blend evaluated at the union of their breakpoints is
// exactly the blend everywhere: VTK's functions and our LUT then see the same TF.
TransferFunction1D blend(const TransferFunction1D& a, const TransferFunction1D& b, double w) {
    auto merged = [](std::vector<double> xs) {
        std::sort(xs.begin(), xs.end());
        xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
        return xs;
    };
    std::vector<double> cx, ox;
    for (const auto* tf : {&a, &b}) {
        for (const ColorPoint& p : tf->color) cx.push_back(p.x);
        for (const OpacityPoint& p : tf->opacity) ox.push_back(p.x);
    }
    TransferFunction1D out;
    out.name = "blend";
    for (double x : merged(cx)) {
        const Rgb ca = a.colorAt(x), cb = b.colorAt(x);
        Rgb c;
        for (int q = 0; q < 3; ++q) c[q] = static_cast<float>((1 - w) * ca[q] + w * cb[q]);
        out.color.push_back({x, c});
    }
    for (double x : merged(ox))
        out.opacity.push_back({x, (1 - w) * a.opacityAt(x) + w * b.opacityAt(x)});
    validate(out, "blended TF");
    return out;
}

// Other jobs on the same cores inflate wall times: the report states the load it ran under.
std::string loadAverage() {
    std::ifstream in("/proc/loadavg");
    std::string one, five;
    return in >> one >> five ? one + " (1 min), " + five + " (5 min)" : "unknown";
}

double meanLevel(const Image& image) {
    const double sum = std::accumulate(image.rgb.begin(), image.rgb.end(), 0.0);
    return image.rgb.empty() ? 0.0 : sum / double(image.rgb.size());
}

RenderSettings makeSettings(const Options& o, const Volume& volume) {
    RenderSettings s;
    s.width = s.height = o.size;
    s.samplesPerVoxel = 2.0;
    s.opacityUnitDistance = *std::min_element(volume.spacing.begin(), volume.spacing.end());
    s.threads = o.threads;
    s.shading.enabled = !o.noShading;  // the defaults are the Phong terms the brief names
    s.earlyTermination = 0.99f;
    s.skipEmptySpace = !o.noSkip;
    return s;
}

Results measure(const Options& o, const Volume& volume, const std::vector<TransferFunction1D>& tfs,
                const Camera& camera, const RenderSettings& settings) {
    Results r;
    // Warm-up frames reuse the first TFs; timed frame f renders tfs[f].
    auto tfAt = [&](int i) -> const TransferFunction1D& {
        return i < o.warmup ? tfs[i % tfs.size()] : tfs[i - o.warmup];
    };
    const int total = o.warmup + o.frames;
    // First, so that a missing X display fails before any timing.
    bench::VtkReference vtk(volume, camera, settings);
    r.vtkThreads = vtk.threads();

    Stopwatch w;
    const PreparedVolume prepared(volume);
    r.prepareMs = w.wallMs();
    const LutDomain domain = prepared.lutDomain(settings, false);

    w = Stopwatch();
    std::vector<Lut> luts;
    for (const auto& tf : tfs) luts.push_back(buildLut(tf, domain));
    const auto support = opacitySupport(luts);  // once over all TFs, as the optimizer does
    r.supportMs = w.wallMs();
    r.supportCells = std::count(support.begin(), support.end(), std::uint8_t{1});
    r.domainCells = static_cast<long long>(domain.valueBins) * domain.gradientBins;

    w = Stopwatch();
    const RayCache cache(prepared, camera, settings, domain, &support);
    r.cacheMs = w.wallMs();
    r.cacheSamples = cache.sampleCount();
    r.cacheBytes = cache.bytes();

    Lut lut;
    for (int i = 0; i < total; ++i) {
        const Stopwatch f;
        buildLut(tfAt(i), domain, lut);
        r.directImage = render(prepared, lut, camera, settings);
        if (i >= o.warmup) r.direct.add(f.wallMs(), f.cpuMs());
    }
    for (int i = 0; i < total; ++i) {
        const Stopwatch f;
        buildLut(tfAt(i), domain, lut);
        const double lutWall = f.wallMs(), lutCpu = f.cpuMs();
        r.cachedImage = cache.render(lut);
        if (i < o.warmup) continue;
        r.cached.add(f.wallMs(), f.cpuMs());
        r.cachedLut.add(lutWall, lutCpu);
        r.cachedRender.add(r.cached.wall.back() - lutWall, r.cached.cpu.back() - lutCpu);
    }
    // The optimizer's mode: each worker renders one candidate on its own thread.
    for (int i = 0; i < total; ++i) {
        const Stopwatch f;
        buildLut(tfAt(i), domain, lut);
        [[maybe_unused]] const Image image = cache.render(lut, 1);
        if (i >= o.warmup) r.cachedOneThread.add(f.wallMs(), f.cpuMs());
    }

    for (int i = 0; i < total; ++i) {
        const Stopwatch f;
        vtk.setTransferFunction(tfAt(i));
        r.vtkImage = vtk.render();
        if (i == 0) r.vtkFirstMs = f.wallMs();
        if (i >= o.warmup) r.vtk.add(f.wallMs(), f.cpuMs());
    }
    return r;
}

void row(const char* name, const Timing& t, double cachedMedian) {
    const double med = t.median();
    std::printf("  %-34s %8.2f %8.2f %8.2f %9.1f %8.2f %8.1fx\n", name, med, t.mean(), t.min(),
                1000.0 / med, median(t.cpu), med / cachedMedian);
}

void report(const Options& o, const Volume& v, const RenderSettings& s, const Results& r) {
    std::printf("tfs-bench-render  %s\n", o.ct.c_str());
    std::printf(
        "volume: %dx%dx%d %s, spacing %.4g %.4g %.4g mm; image %dx%d; orthographic, "
        "azimuth 0, elevation -90, zoom 1\n",
        v.dims[0], v.dims[1], v.dims[2], toString(v.sourceType), v.spacing[0], v.spacing[1],
        v.spacing[2], s.width, s.height);
    std::printf(
        "render: %.0f samples/voxel (step %.4g mm), opacity unit %.4g mm, %s, "
        "early stop %.2f\n",
        s.samplesPerVoxel, s.opacityUnitDistance / s.samplesPerVoxel, s.opacityUnitDistance,
        s.shading.enabled ? "Phong headlight (.25/.65/.25/24)" : "unshaded", s.earlyTermination);
    std::printf("TF: %d frames blending ct-skin.json -> ct-bone.json (+%d warm-up)\n", o.frames,
                o.warmup);
    std::printf("empty-space skipping: %s\n", s.skipEmptySpace ? "on" : "off");
    std::printf("threads: tfstudio %d, VTK mapper %d, hardware %d; load average at start %s\n\n",
                resolveThreads(o.threads), r.vtkThreads, resolveThreads(0), r.loadAverage.c_str());

    std::printf("one-off costs\n");
    std::printf("  load volume            %9.1f ms\n", r.loadMs);
    std::printf("  PreparedVolume         %9.1f ms  (value + gradient per voxel)\n", r.prepareMs);
    std::printf("  support over %3d LUTs  %9.1f ms  (%lld of %lld cells)\n", o.frames, r.supportMs,
                r.supportCells, r.domainCells);
    std::printf("  RayCache build         %9.1f ms  (%zu samples, %.1f MiB)\n", r.cacheMs,
                r.cacheSamples, r.cacheBytes / (1024.0 * 1024.0));
    std::printf("  VTK first frame        %9.1f ms  (includes its gradient encoding)\n\n",
                r.vtkFirstMs);

    const double cm = r.cached.median();
    std::printf(
        "per frame, ms (wall; cpu = all threads)  median     mean      min  frames/s"
        "  cpu med  vs cached\n");
    row("direct (buildLut + render)", r.direct, cm);
    row("cached (buildLut + cache.render)", r.cached, cm);
    row("  of which buildLut", r.cachedLut, cm);
    row("  of which cache.render", r.cachedRender, cm);
    row("cached, 1 thread", r.cachedOneThread, cm);
    row("VTK fixed-point (TF, Render, read)", r.vtk, cm);

    const double vtkRatio = r.vtk.median() / cm;
    std::printf("\nratios (medians): VTK/cached = %.1f, direct/cached = %.1f\n", vtkRatio,
                r.direct.median() / cm);
    const double directRatio = r.vtk.median() / r.direct.median();
    std::printf(
        "targets: cached <= 3 ms per frame: %s; VTK/cached >= 10: %s; VTK/direct = %.2f >= 3: "
        "%s\n",
        cm <= 3.0 ? "met" : "MISSED", vtkRatio >= 10.0 ? "met" : "MISSED", directRatio,
        directRatio >= 3.0 ? "met" : "MISSED");
    const auto dc = compareImages(r.directImage, r.cachedImage);
    const auto cv = compareImages(r.cachedImage, r.vtkImage);
    std::printf(
        "last frame, mean|max abs difference (0..255): direct vs cached %.2f|%d, "
        "cached vs VTK %.2f|%d\n",
        dc.meanAbs, dc.maxAbs, cv.meanAbs, cv.maxAbs);
    std::printf("last frame, mean level (0..255): direct %.1f, cached %.1f, VTK %.1f\n",
                meanLevel(r.directImage), meanLevel(r.cachedImage), meanLevel(r.vtkImage));
}

int run(int argc, char** argv) {
    Options o;
    CLI::App app{"Render benchmark: direct vs cached vs VTK's fixed-point ray caster"};
    app.add_option("ct", o.ct, "CT volume (e.g. samples/data/ct-head.nhdr)")->required();
    app.add_option("tfdir", o.tfDir, "folder with ct-skin.json and ct-bone.json")->required();
    app.add_option("--frames", o.frames, "timed frames per path")->check(CLI::Range(1, 100000));
    app.add_option("--size", o.size, "image width = height")->check(CLI::Range(16, 4096));
    app.add_option("--warmup", o.warmup, "untimed frames first")->check(CLI::Range(0, 1000));
    app.add_option("--threads", o.threads, "threads for every path (0 = all cores)")
        ->check(CLI::Range(0, 256));
    app.add_option("--out", o.out, "folder for the last frame of each path as PNG");
    app.add_flag("--no-shading", o.noShading, "unshaded (emission-absorption) on every path");
    app.add_flag("--no-skip", o.noSkip, "direct path and cache build without empty-space skipping");
    CLI11_PARSE(app, argc, argv);

    if (!o.out.empty()) std::filesystem::create_directories(o.out);  // fail before the work
    const std::string load = loadAverage();
    const Stopwatch w;
    const Volume volume = loadVolume(o.ct);
    const double loadMs = w.wallMs();
    const auto skin = load1D(std::filesystem::path(o.tfDir) / "ct-skin.json");
    const auto bone = load1D(std::filesystem::path(o.tfDir) / "ct-bone.json");
    std::vector<TransferFunction1D> tfs;
    for (int f = 0; f < o.frames; ++f)
        tfs.push_back(blend(skin, bone, o.frames == 1 ? 1.0 : f / (o.frames - 1.0)));

    Camera camera;
    camera.elevation = -90.0;  // face-on for this CT
    const RenderSettings settings = makeSettings(o, volume);
    Results r = measure(o, volume, tfs, camera, settings);
    r.loadAverage = load;
    r.loadMs = loadMs;
    report(o, volume, settings, r);

    if (!o.out.empty()) {
        const std::filesystem::path dir(o.out);
        writePng(dir / "direct.png", r.directImage);
        writePng(dir / "cached.png", r.cachedImage);
        writePng(dir / "vtk.png", r.vtkImage);
        std::printf("images: %s/{direct,cached,vtk}.png\n", o.out.c_str());
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const tfs::InputError& e) {
        std::fprintf(stderr, "tfs-bench-render: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tfs-bench-render: %s\n", e.what());
        return 1;
    }
}
