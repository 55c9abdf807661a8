// tfs-bench-make-clinical: a clinical-size CT for the benchmarks, made by resampling a smaller
// one (trilinear, same physical extent) and written as int16 NRRD (detached raw data). Usage:
//   tfs-bench-make-clinical IN OUT.nhdr [--dims 512,512,460]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "tfs/core/error.h"
#include "tfs/io/volume_io.h"

namespace {

using namespace tfs;

float sampleAt(const Volume& v, double x, double y, double z) {
    const double p[3] = {x, y, z};
    int i[3];
    double f[3];
    for (int q = 0; q < 3; ++q) {
        i[q] = std::clamp(static_cast<int>(p[q]), 0, v.dims[q] - 2);
        f[q] = std::clamp(p[q] - i[q], 0.0, 1.0);
    }
    double out = 0;
    for (int c = 0; c < 8; ++c) {
        const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
        const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
        out += w * v.at(i[0] + dx, i[1] + dy, i[2] + dz);
    }
    return static_cast<float>(out);
}

int run(int argc, char** argv) {
    std::string in, out, dimsText = "512,512,460";
    CLI::App app{"Resample a CT to a clinical size, written as int16 NRRD"};
    app.add_option("input", in, "volume to resample")->required();
    app.add_option("output", out, "output .nhdr (the .raw beside it)")->required();
    app.add_option("--dims", dimsText, "voxels along x,y,z");
    CLI11_PARSE(app, argc, argv);
    std::array<int, 3> dims{};
    if (std::sscanf(dimsText.c_str(), "%d,%d,%d", &dims[0], &dims[1], &dims[2]) != 3 ||
        *std::min_element(dims.begin(), dims.end()) < 2)
        throw InputError(dimsText, "--dims needs three sizes >= 2, e.g. 512,512,460");

    const Volume src = loadVolume(in);
    std::array<double, 3> spacing{}, scale{};
    for (int q = 0; q < 3; ++q) {
        scale[q] = double(src.dims[q] - 1) / (dims[q] - 1);  // new index -> old index
        spacing[q] = src.spacing[q] * scale[q];
    }
    const std::filesystem::path header(out);
    std::filesystem::path raw = header;
    raw.replace_extension(".raw");
    std::ofstream data(raw, std::ios::binary);
    if (!data) throw InputError(raw.string(), "cannot be written");
    std::vector<std::int16_t> row(dims[0]);
    for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j) {
            for (int i = 0; i < dims[0]; ++i) {
                const float v = sampleAt(src, i * scale[0], j * scale[1], k * scale[2]);
                row[i] = static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L));
            }
            data.write(reinterpret_cast<const char*>(row.data()),
                       std::streamsize(row.size() * sizeof(std::int16_t)));  // little endian
        }
    if (!data) throw InputError(raw.string(), "write failed");
    std::ofstream h(header);
    h << "NRRD0004\n# resampled from " << in << " by tfs-bench-make-clinical\ntype: int16\n"
      << "dimension: 3\nsizes: " << dims[0] << " " << dims[1] << " " << dims[2] << "\n"
      << "spacings: " << spacing[0] << " " << spacing[1] << " " << spacing[2] << "\n"
      << "endian: little\nencoding: raw\ndata file: " << raw.filename().string() << "\n";
    if (!h) throw InputError(header.string(), "cannot be written");
    std::printf("wrote %s (%dx%dx%d int16, spacing %.4g %.4g %.4g mm)\n", out.c_str(), dims[0],
                dims[1], dims[2], spacing[0], spacing[1], spacing[2]);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const tfs::InputError& e) {
        std::fprintf(stderr, "tfs-bench-make-clinical: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tfs-bench-make-clinical: %s\n", e.what());
        return 1;
    }
}
