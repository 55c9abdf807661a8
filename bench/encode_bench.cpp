// tfs-bench-encode: H.264 encoding throughput of tfs::video::VideoEncoder against the ffmpeg
// command line encoding the same frames (raw RGB piped in), in one run, at each size. Usage:
//   tfs-bench-encode CT.nhdr TF.json [--frames N] [--sizes 512,1080] [--threads T] [--out DIR]
// The frames are a slow turn around the CT: keyframes rendered every 8 frames, in-betweens
// cross-faded, like a tweened tfstudio animation. Only encoding is timed (frames are in memory).
#include <sys/resource.h>
#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tfs/core/error.h"
#include "tfs/core/image.h"
#include "tfs/export/video_encoder.h"
#include "tfs/export/video_reader.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/tf_io.h"

namespace {

using namespace tfs;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Options {
    std::string ct, tf, out = "encode-bench-out";
    std::vector<int> sizes{512, 1080};
    int frames = 60, threads = 0, crf = 18;
    std::string preset = "medium";
    bool allCodecs = false;
};

struct Timing {
    double wallS = 0, cpuS = 0;  // cpu: this process and its children, all threads
    std::uintmax_t bytes = 0;
};

double cpuSeconds() {
    double s = 0;
    for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
        rusage u{};
        getrusage(who, &u);
        s += u.ru_utime.tv_sec + u.ru_stime.tv_sec +
             1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    }
    return s;
}

template <typename F>
Timing timed(F&& f, const fs::path& output) {
    const double cpu0 = cpuSeconds();
    const auto t0 = Clock::now();
    f();
    Timing t;
    t.wallS = std::chrono::duration<double>(Clock::now() - t0).count();
    t.cpuS = cpuSeconds() - cpu0;
    t.bytes = fs::file_size(output);
    return t;
}

std::vector<Image> makeFrames(const PreparedVolume& volume, const TransferFunction& tf, int w,
                              int h, int count) {
    RenderSettings settings;
    settings.width = w;
    settings.height = h;
    settings.background = {0.08f, 0.08f, 0.1f};
    const int keyEvery = 8;
    std::vector<Image> keys;
    for (int k = 0; k <= (count - 1) / keyEvery + 1; ++k) {
        Camera camera;
        camera.elevation = -90.0;  // face-on for this CT
        camera.azimuth = 3.0 * k;
        keys.push_back(render(volume, tf, camera, settings));
    }
    std::vector<Image> frames;
    for (int i = 0; i < count; ++i) {
        const Image& a = keys[i / keyEvery];
        const Image& b = keys[i / keyEvery + 1];
        const double t = double(i % keyEvery) / keyEvery;
        Image f(w, h);
        for (std::size_t j = 0; j < f.rgb.size(); ++j)
            f.rgb[j] = static_cast<std::uint8_t>(a.rgb[j] * (1 - t) + b.rgb[j] * t + 0.5);
        frames.push_back(std::move(f));
    }
    return frames;
}

std::string ffmpegCommand(const Options& o, int w, int h, const fs::path& out) {
    std::string cmd = "ffmpeg -v error -y -f rawvideo -pix_fmt rgb24 -s " + std::to_string(w) +
                      "x" + std::to_string(h) + " -r 30 -i - -c:v libx264 -crf " +
                      std::to_string(o.crf) + " -preset " + o.preset + " -pix_fmt yuv420p";
    if (o.threads > 0) cmd += " -threads " + std::to_string(o.threads);
    return cmd + " '" + out.string() + "'";
}

void encodeWithFfmpeg(const std::string& cmd, const std::vector<Image>& frames) {
    FILE* pipe = popen(cmd.c_str(), "w");
    if (!pipe) throw Error("cannot start: " + cmd);
    for (const Image& f : frames) std::fwrite(f.rgb.data(), 1, f.rgb.size(), pipe);
    const int status = pclose(pipe);
    if (status != 0) throw Error("ffmpeg failed (" + std::to_string(status) + "): " + cmd);
}

void encodeWithTfs(const Options& o, const std::vector<Image>& frames, const fs::path& out,
                   video::Codec codec = video::Codec::H264) {
    video::EncoderSettings s;
    s.codec = codec;
    s.width = frames[0].width;
    s.height = frames[0].height;
    s.fps = 30;
    s.crf = o.crf;
    s.preset = o.preset;
    s.threads = o.threads;
    video::VideoEncoder enc(out, s);
    for (const Image& f : frames) enc.add(f, 1.0 / 30);
    enc.finish();
}

void row(const char* name, const Timing& t, int frames) {
    std::printf("  %-22s %8.2f fps  %7.2f s wall  %7.2f s cpu  %9.1f KiB\n", name, frames / t.wallS,
                t.wallS, t.cpuS, t.bytes / 1024.0);
}

// Every other codec once, on the same frames (a PNG sequence's size is its folder's).
void allCodecs(const Options& o, const std::vector<Image>& frames) {
    using video::Codec;
    for (Codec codec : {Codec::H265, Codec::VP9, Codec::ProRes, Codec::Gif, Codec::PngSequence}) {
        const fs::path out =
            fs::path(o.out) / (std::string(video::toString(codec)) + "-" +
                               std::to_string(frames[0].width) + video::defaultExtension(codec));
        const double cpu0 = cpuSeconds();
        const auto t0 = Clock::now();
        encodeWithTfs(o, frames, out, codec);
        Timing t;
        t.wallS = std::chrono::duration<double>(Clock::now() - t0).count();
        t.cpuS = cpuSeconds() - cpu0;
        if (fs::is_directory(out))
            for (const auto& e : fs::directory_iterator(out)) t.bytes += e.file_size();
        else
            t.bytes = fs::file_size(out);
        row(video::toString(codec), t, static_cast<int>(frames.size()));
    }
}

int run(int argc, char** argv) {
    Options o;
    CLI::App app{"H.264 encoding: tfs::video::VideoEncoder vs the ffmpeg command line"};
    app.add_option("ct", o.ct, "CT volume (e.g. samples/data/ct-head.nhdr)")->required();
    app.add_option("tf", o.tf, "transfer function (e.g. samples/tf/ct-skull-skin.json)")
        ->required();
    app.add_option("--frames", o.frames, "frames per encode")->check(CLI::Range(2, 100000));
    app.add_option("--sizes", o.sizes, "frame heights: 512 (512x512) or 1080 (1920x1080)")
        ->delimiter(',');
    app.add_option("--threads", o.threads, "encoder threads for both (0 = libx264's choice)");
    app.add_option("--preset", o.preset, "x264 preset for both");
    app.add_option("--crf", o.crf, "x264 crf for both");
    app.add_option("--out", o.out, "folder for the encoded files");
    app.add_flag("--all-codecs", o.allCodecs, "also time every other codec once at each size");
    CLI11_PARSE(app, argc, argv);

    fs::create_directories(o.out);
    const Volume volume = loadVolume(o.ct);
    const PreparedVolume prepared(volume);
    const TransferFunction tf = loadTransferFunction(o.tf);
    std::printf("H.264 crf %d preset %s, %d frames at 30 fps, threads %d (0 = auto), %u cores\n",
                o.crf, o.preset.c_str(), o.frames, o.threads, std::thread::hardware_concurrency());
    for (int size : o.sizes) {
        const int w = size == 1080 ? 1920 : size, h = size;
        const std::vector<Image> frames = makeFrames(prepared, tf, w, h, o.frames);
        const fs::path ours = fs::path(o.out) / ("tfs-" + std::to_string(w) + ".mp4");
        const fs::path theirs = fs::path(o.out) / ("ffmpeg-" + std::to_string(w) + ".mp4");
        const std::string cmd = ffmpegCommand(o, w, h, theirs);
        // Alternate, best of two each, so that a burst of other work on the shared cores does
        // not land on one side only.
        Timing a = timed([&] { encodeWithTfs(o, frames, ours); }, ours);
        Timing b = timed([&] { encodeWithFfmpeg(cmd, frames); }, theirs);
        const Timing a2 = timed([&] { encodeWithTfs(o, frames, ours); }, ours);
        const Timing b2 = timed([&] { encodeWithFfmpeg(cmd, frames); }, theirs);
        if (a2.wallS < a.wallS) a = a2;
        if (b2.wallS < b.wallS) b = b2;
        std::printf("%dx%d (best of 2)\n", w, h);
        row("tfs::video (libav)", a, o.frames);
        row("ffmpeg command line", b, o.frames);
        std::printf("  ratio ours/ffmpeg wall time %.2f (target <= 1.2: %s), cpu %.2f\n",
                    a.wallS / b.wallS, a.wallS <= 1.2 * b.wallS ? "met" : "MISSED",
                    a.cpuS / b.cpuS);
        const auto info = video::probeVideo(ours);
        std::printf("  check: %s %s %s %dx%d %d frames\n  ffmpeg: %s\n", info.container.c_str(),
                    info.codec.c_str(), info.pixelFormat.c_str(), info.width, info.height,
                    info.frames, cmd.c_str());
        if (o.allCodecs) allCodecs(o, frames);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const tfs::Error& e) {
        std::fprintf(stderr, "tfs-bench-encode: %s\n", e.what());
        return 1;
    }
}
