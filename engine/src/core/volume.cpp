#include "tfs/core/volume.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tfs/core/error.h"
#include "tfs/core/parallel.h"

namespace tfs {

const char* toString(ScalarType type) {
    switch (type) {
        case ScalarType::UInt8:
            return "uint8";
        case ScalarType::Int8:
            return "int8";
        case ScalarType::UInt16:
            return "uint16";
        case ScalarType::Int16:
            return "int16";
        case ScalarType::UInt32:
            return "uint32";
        case ScalarType::Int32:
            return "int32";
        case ScalarType::Float32:
            return "float32";
        case ScalarType::Float64:
            return "float64";
    }
    return "unknown";
}

ScalarType parseScalarType(const std::string& name) {
    // NRRD allows several spellings of each type; accept the common ones.
    if (name == "uint8" || name == "uchar" || name == "unsigned char" || name == "uint8_t")
        return ScalarType::UInt8;
    if (name == "int8" || name == "char" || name == "signed char" || name == "int8_t")
        return ScalarType::Int8;
    if (name == "uint16" || name == "ushort" || name == "unsigned short" || name == "uint16_t")
        return ScalarType::UInt16;
    if (name == "int16" || name == "short" || name == "signed short" || name == "int16_t")
        return ScalarType::Int16;
    if (name == "uint32" || name == "uint" || name == "unsigned int" || name == "uint32_t")
        return ScalarType::UInt32;
    if (name == "int32" || name == "int" || name == "signed int" || name == "int32_t")
        return ScalarType::Int32;
    if (name == "float32" || name == "float") return ScalarType::Float32;
    if (name == "float64" || name == "double") return ScalarType::Float64;
    throw InputError("unknown scalar type '" + name +
                     "' (expected uint8, int8, uint16, int16, uint32, int32, float32, float64)");
}

std::size_t byteSize(ScalarType type) {
    switch (type) {
        case ScalarType::UInt8:
        case ScalarType::Int8:
            return 1;
        case ScalarType::UInt16:
        case ScalarType::Int16:
            return 2;
        case ScalarType::UInt32:
        case ScalarType::Int32:
        case ScalarType::Float32:
            return 4;
        case ScalarType::Float64:
            return 8;
    }
    return 0;
}

namespace {

std::string compact(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace

std::array<float, 2> valueRange(const Volume& volume) {
    if (volume.data.empty()) throw InputError(volume.source, "volume holds no voxels");
    // Slabs in parallel (a clinical CT is half a gigabyte of floats); minima and maxima merge
    // exactly.
    constexpr int kSlabs = 64;
    const std::size_t n = volume.data.size();
    std::array<float, kSlabs> lo, hi;
    lo.fill(std::numeric_limits<float>::infinity());
    hi.fill(-std::numeric_limits<float>::infinity());
    std::array<bool, kSlabs> bad{};
    parallelFor(kSlabs, 0, [&](int s) {
        // Locals: slabs that share cache lines must not write them per voxel.
        float l = lo[s], h = hi[s];
        bool finite = true;
        for (std::size_t i = n * s / kSlabs, e = n * (s + 1) / kSlabs; i < e; ++i) {
            const float v = volume.data[i];
            finite = finite && std::isfinite(v);
            l = v < l ? v : l;
            h = v > h ? v : h;
        }
        lo[s] = l;
        hi[s] = h;
        bad[s] = !finite;
    });
    for (bool b : bad)
        if (b) throw InputError(volume.source, "volume holds NaN or infinite values");
    return {*std::min_element(lo.begin(), lo.end()), *std::max_element(hi.begin(), hi.end())};
}

void makeRightHanded(Volume& volume) {
    const auto& a = volume.axes;
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if (det >= 0.0) return;
    const std::size_t slice = static_cast<std::size_t>(volume.dims[0]) * volume.dims[1];
    const int n = volume.dims[2];
    if (volume.data.size() == slice * n)
        for (int k = 0; k < n / 2; ++k)
            std::swap_ranges(volume.data.begin() + k * slice, volume.data.begin() + (k + 1) * slice,
                             volume.data.begin() + (n - 1 - k) * slice);
    for (int c = 0; c < 3; ++c) {
        volume.origin[c] += (n - 1) * volume.spacing[2] * volume.axes[2][c];
        volume.axes[2][c] = -volume.axes[2][c];
    }
}

std::array<float, 2> validate(const Volume& volume) {
    for (int d : volume.dims)
        if (d < 1)
            throw InputError(volume.source, "dimensions must be positive, got " +
                                                std::to_string(volume.dims[0]) + "x" +
                                                std::to_string(volume.dims[1]) + "x" +
                                                std::to_string(volume.dims[2]));
    for (double s : volume.spacing)
        if (!(s > 0.0) || !std::isfinite(s))
            throw InputError(volume.source, "voxel spacing must be positive and finite");
    // Beyond these the renderer's voxel-index arithmetic (float) loses the volume: an atom is
    // 1e-7 mm, the largest scanner bore 1e3.
    for (double s : volume.spacing)
        if (s < 1e-9 || s > 1e9)
            throw InputError(volume.source,
                             "voxel spacing " + compact(s) + " mm lies outside [1e-9, 1e9] mm");
    for (double o : volume.origin)
        if (!std::isfinite(o)) throw InputError(volume.source, "origin is not finite");
    if (volume.data.size() != volume.voxelCount())
        throw InputError(volume.source, "holds " + std::to_string(volume.data.size()) +
                                            " voxels, dimensions need " +
                                            std::to_string(volume.voxelCount()));
    return valueRange(volume);
}

}  // namespace tfs
