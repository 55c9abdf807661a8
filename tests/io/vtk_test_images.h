#pragma once
// vtkImageData with known voxels, for the tests that write through VTK's own writers.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <array>

#include "io_test_files.h"

namespace tfs::test {

/// A ramp image (rampValue + offset in every component) of VTK scalar type `vtkType`.
inline vtkSmartPointer<vtkImageData> rampImage(const std::array<int, 3>& dims, int vtkType,
                                               float offset = 0.0f,
                                               std::array<double, 3> spacing = {0.5, 0.75, 2.5},
                                               std::array<double, 3> origin = {0, 0, 0},
                                               int components = 1) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(dims[0], dims[1], dims[2]);
    image->SetSpacing(spacing.data());
    image->SetOrigin(origin.data());
    image->AllocateScalars(vtkType, components);
    for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j)
            for (int i = 0; i < dims[0]; ++i)
                for (int c = 0; c < components; ++c)
                    image->SetScalarComponentFromFloat(i, j, k, c, rampValue(i, j, k, offset));
    return image;
}

}  // namespace tfs::test
