#pragma once
// From a stack of DICOM slices to a regular grid, the way dcm2niix and 3D Slicer do it: slices
// sorted by position along the slice normal, a gantry tilt corrected by shifting each slice in
// its plane, variable slice spacing resampled to the smallest step. No GDCM here.
#include <array>
#include <string>
#include <vector>

#include "tfs/core/volume.h"

namespace tfs::io_detail {

struct StackSlice {
    std::array<double, 3> position{0, 0, 0};  ///< ImagePositionPatient of its first pixel
    std::vector<float> values;                ///< rows x columns, row-major, data units
    std::string name;                         ///< file name, for messages
};

struct SliceStack {
    int columns = 0, rows = 0;
    double columnSpacing = 1.0;                           ///< mm between columns (along `row`)
    double rowSpacing = 1.0;                              ///< mm between rows (along `column`)
    std::array<double, 3> row{1, 0, 0}, column{0, 1, 0};  ///< ImageOrientationPatient
    bool orientationKnown = false;
    std::vector<StackSlice> slices;
};

/// A gap wider than this many times the smallest slice step is refused as missing slices.
constexpr double kMaxGapRatio = 8.0;

/// The regular volume of `stack` (slices in any order): axes row, column, normal; origin at the
/// lowest slice's position; a notice for each correction made. Throws InputError naming `file`
/// when two slices share a position or a gap exceeds kMaxGapRatio times the smallest step.
Volume stackToVolume(SliceStack stack, const std::string& file);

}  // namespace tfs::io_detail
