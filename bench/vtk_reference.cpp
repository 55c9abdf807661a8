#include "vtk_reference.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "tfs/core/error.h"

namespace tfs::bench {

struct VtkReference::Impl {
    vtkNew<vtkImageData> data;
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkFixedPointVolumeRayCastMapper> mapper;
    vtkNew<vtkVolume> actor;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderWindow> window;
    vtkNew<vtkUnsignedCharArray> pixels;
    int width = 0, height = 0;
};

namespace {

// CT data is integral: hand VTK shorts, the type its fixed-point mapper classifies natively.
void fillScalars(const Volume& v, vtkImageData* data) {
    data->SetDimensions(v.dims[0], v.dims[1], v.dims[2]);
    data->SetSpacing(v.spacing.data());
    data->SetOrigin(v.origin.data());
    const bool integral = v.sourceType == ScalarType::Int16 || v.sourceType == ScalarType::UInt8 ||
                          v.sourceType == ScalarType::Int8;
    if (integral) {
        data->AllocateScalars(VTK_SHORT, 1);
        auto* out = static_cast<short*>(data->GetScalarPointer());
        for (std::size_t i = 0; i < v.data.size(); ++i)
            out[i] = static_cast<short>(std::lround(v.data[i]));
    } else {
        data->AllocateScalars(VTK_FLOAT, 1);
        std::memcpy(data->GetScalarPointer(), v.data.data(), v.data.size() * sizeof(float));
    }
}

}  // namespace

VtkReference::VtkReference(const Volume& volume, const Camera& camera,
                           const RenderSettings& settings)
    : impl_(std::make_unique<Impl>()) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        throw Error(
            "VTK's mapper needs an X display (no EGL/OSMesa in this VTK): run under "
            "xvfb-run -a -s \"-screen 0 1024x768x24\"");
    Impl& m = *impl_;
    m.width = settings.width;
    m.height = settings.height;
    fillScalars(volume, m.data);

    const double minSpacing = *std::min_element(volume.spacing.begin(), volume.spacing.end());
    const double unit =
        settings.opacityUnitDistance > 0.0 ? settings.opacityUnitDistance : minSpacing;
    m.property->SetColor(m.color);
    m.property->SetScalarOpacity(m.opacity);
    m.property->SetInterpolationTypeToLinear();
    m.property->SetScalarOpacityUnitDistance(unit);
    if (settings.shading.enabled) m.property->ShadeOn();
    m.property->SetAmbient(settings.shading.ambient);
    m.property->SetDiffuse(settings.shading.diffuse);
    m.property->SetSpecular(settings.shading.specular);
    m.property->SetSpecularPower(settings.shading.specularPower);

    m.mapper->SetInputData(m.data);
    m.mapper->SetAutoAdjustSampleDistances(0);
    m.mapper->SetSampleDistance(minSpacing / settings.samplesPerVoxel);
    m.mapper->SetImageSampleDistance(1.0);
    if (settings.threads > 0) m.mapper->SetNumberOfThreads(settings.threads);
    // Clipping as VTK has it: the cropping region (sub-volume) and clipping planes, whose
    // normals point into the kept half as ours do.
    if (settings.clipping.box) {
        m.mapper->CroppingOn();
        m.mapper->SetCroppingRegionPlanes(settings.clipping.box->bounds.data());
        m.mapper->SetCroppingRegionFlagsToSubVolume();
    }
    for (const ClipPlane& p : settings.clipping.planes) {
        vtkNew<vtkPlane> plane;
        plane->SetNormal(p.normal.data());
        plane->SetOrigin(p.normal[0] * p.d, p.normal[1] * p.d, p.normal[2] * p.d);
        m.mapper->AddClippingPlane(plane);
    }
    m.actor->SetMapper(m.mapper);
    m.actor->SetProperty(m.property);

    m.renderer->AddVolume(m.actor);
    m.renderer->SetBackground(settings.background[0], settings.background[1],
                              settings.background[2]);
    // Our camera's frame, so both views agree by construction (VTK's Elevation(+-90) alone
    // would leave view-up parallel to the view direction).
    const auto e = volume.extent();
    const std::array<double, 3> centre{volume.origin[0] + e[0] / 2, volume.origin[1] + e[1] / 2,
                                       volume.origin[2] + e[2] / 2};
    const double radius = 0.5 * std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    const CameraFrame f = makeFrame(camera, centre, radius);
    vtkCamera* cam = m.renderer->GetActiveCamera();
    cam->SetFocalPoint(centre.data());
    cam->SetPosition(centre[0] - f.direction[0] * 3 * radius,
                     centre[1] - f.direction[1] * 3 * radius,
                     centre[2] - f.direction[2] * 3 * radius);
    cam->SetViewUp(f.up.data());
    if (f.projection == Projection::Orthographic) {
        cam->ParallelProjectionOn();
        cam->SetParallelScale(f.halfHeight);
    } else {
        cam->SetViewAngle(2.0 * std::atan(f.halfHeight) * 180.0 / 3.14159265358979323846);
    }
    m.renderer->ResetCameraClippingRange();

    m.window->SetOffScreenRendering(1);
    m.window->SetSize(m.width, m.height);
    m.window->AddRenderer(m.renderer);
}

VtkReference::~VtkReference() = default;

void VtkReference::setTransferFunction(const TransferFunction1D& tf) {
    Impl& m = *impl_;
    m.color->RemoveAllPoints();
    for (const ColorPoint& p : tf.color) m.color->AddRGBPoint(p.x, p.rgb[0], p.rgb[1], p.rgb[2]);
    m.opacity->RemoveAllPoints();
    for (const OpacityPoint& p : tf.opacity) m.opacity->AddPoint(p.x, p.alpha);
}

Image VtkReference::render() {
    Impl& m = *impl_;
    m.window->Render();
    m.window->GetPixelData(0, 0, m.width - 1, m.height - 1, 0, m.pixels);
    if (m.pixels->GetNumberOfTuples() != vtkIdType(m.width) * m.height)
        throw Error("VTK returned " + std::to_string(m.pixels->GetNumberOfTuples()) +
                    " pixels, expected " + std::to_string(m.width * m.height));
    // VTK's rows run bottom to top; ours top to bottom.
    Image image(m.width, m.height);
    const int comps = m.pixels->GetNumberOfComponents();
    const unsigned char* src = m.pixels->GetPointer(0);
    for (int y = 0; y < m.height; ++y) {
        const unsigned char* row = src + std::size_t(m.height - 1 - y) * m.width * comps;
        for (int x = 0; x < m.width; ++x) std::memcpy(image.pixel(x, y), row + x * comps, 3);
    }
    return image;
}

int VtkReference::threads() const { return impl_->mapper->GetNumberOfThreads(); }

}  // namespace tfs::bench
